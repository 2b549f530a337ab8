// Values for PostgreSQL (values.hpp).
#include "values.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "benchlog/value.hpp"
#include "detail.hpp"

namespace benchlog::postgres::detail {

namespace {

std::string_view real_text( double v, char ( &buffer )[ 32 ] ) noexcept
{
   if( std::isnan( v ) ) {
      return "NaN";
   }
   if( std::isinf( v ) ) {
      return v > 0 ? "Infinity" : "-Infinity";
   }
   return format_shortest( v, buffer );
}

// COPY's text format: backslash escapes for the four characters that frame it.
void append_copy_text( std::string& out, std::string_view v )
{
   std::size_t from = 0;
   for( std::size_t i = 0; i < v.size(); ++i ) {
      const char c = v[ i ];
      const char* e = nullptr;
      switch( c ) {
         case '\\':
            e = "\\\\";
            break;
         case '\n':
            e = "\\n";
            break;
         case '\r':
            e = "\\r";
            break;
         case '\t':
            e = "\\t";
            break;
         case '\0':
            refuse_nul( v );
            break;
         default:
            continue;
      }
      out.append( v.data() + from, i - from );
      out += e;
      from = i + 1;
   }
   out.append( v.data() + from, v.size() - from );
}

}  // namespace

pg_kind kind_of( std::string_view pg_type ) noexcept
{
   if( pg_type == "bigint" || pg_type == "integer" || pg_type == "smallint" ) {
      return pg_kind::integer;
   }
   if( pg_type == "double precision" || pg_type == "real" ) {
      return pg_kind::real;
   }
   return pg_kind::text;
}

void refuse_nul( std::string_view s )
{
   if( std::memchr( s.data(), '\0', s.size() ) != nullptr ) {
      throw error( "a value contains a NUL character, which PostgreSQL text cannot hold", false );
   }
}

std::optional< std::string > render( const slot& s, pg_kind k )
{
   switch( s.k ) {
      case slot::kind::unset:
      case slot::kind::null:
         return std::nullopt;
      case slot::kind::integer:
         return std::to_string( s.i );
      case slot::kind::real: {
         char buffer[ 32 ];
         return std::string( real_text( s.r, buffer ) );
      }
      case slot::kind::text:
         break;
   }
   refuse_nul( s.s );
   std::string normalized;
   if( k == pg_kind::real && normalize_real( s.s, normalized ) ) {
      return normalized;
   }
   return std::string( s.s );
}

void append_copy_value( std::string& out, const slot& s, pg_kind k )
{
   switch( s.k ) {
      case slot::kind::unset:
      case slot::kind::null:
         out += "\\N";
         return;
      case slot::kind::integer: {
         char buffer[ 24 ];
         const auto [ p, ec ] = std::to_chars( buffer, buffer + sizeof( buffer ), s.i );
         out.append( buffer, std::size_t( p - buffer ) );
         return;
      }
      case slot::kind::real: {
         char buffer[ 32 ];
         out += real_text( s.r, buffer );
         return;
      }
      case slot::kind::text:
         break;
   }
   std::string normalized;
   if( k == pg_kind::real && normalize_real( s.s, normalized ) ) {
      out += normalized;
      return;
   }
   append_copy_text( out, s.s );
}

std::optional< double > time_key( const slot& s )
{
   switch( s.k ) {
      case slot::kind::integer:
         return double( s.i );
      case slot::kind::real:
         return s.r == 0.0 ? 0.0 : s.r;
      case slot::kind::text: {
         const std::string t( s.s );
         char* end = nullptr;
         const double v = std::strtod( t.c_str(), &end );
         if( t.empty() || end != t.c_str() + t.size() ) {
            return std::nullopt;
         }
         return v == 0.0 ? 0.0 : v;
      }
      default:
         return std::nullopt;
   }
}

}  // namespace benchlog::postgres::detail
