// JSON text of strings and cells (spec/json.md, "Values").
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/model.hpp"

#include "benchlog/detail/number_text.hpp"
#include "benchlog/detail/output_buffer.hpp"
#include "benchlog/detail/row_scan.hpp"
#include "benchlog/value.hpp"

namespace benchlog::json::detail {

using benchlog::detail::output_buffer;

// Bytes that are not UTF-8 are written as U+EF80..U+EFFF (byte 0x80..0xFF), so
// that any log, whatever its encoding, survives the round trip.
inline constexpr unsigned private_byte_base = 0xEF00;

// Length of the valid UTF-8 sequence at s[i], or 0.
inline std::size_t utf8_length( std::string_view s, std::size_t i ) noexcept
{
   const auto b = [ & ]( std::size_t k ) { return static_cast< unsigned char >( s[ k ] ); };
   const unsigned c = b( i );
   const auto cont = [ & ]( std::size_t k ) { return k < s.size() && ( b( k ) & 0xC0 ) == 0x80; };
   if( c >= 0xC2 && c <= 0xDF ) {
      return cont( i + 1 ) ? 2 : 0;
   }
   if( c >= 0xE0 && c <= 0xEF ) {
      if( !cont( i + 1 ) || !cont( i + 2 ) ) {
         return 0;
      }
      const unsigned c1 = b( i + 1 );
      if( ( c == 0xE0 && c1 < 0xA0 ) || ( c == 0xED && c1 >= 0xA0 ) ) {
         return 0;   // overlong, or a surrogate
      }
      return 3;
   }
   if( c >= 0xF0 && c <= 0xF4 ) {
      if( !cont( i + 1 ) || !cont( i + 2 ) || !cont( i + 3 ) ) {
         return 0;
      }
      const unsigned c1 = b( i + 1 );
      if( ( c == 0xF0 && c1 < 0x90 ) || ( c == 0xF4 && c1 >= 0x90 ) ) {
         return 0;
      }
      return 4;
   }
   return 0;
}

inline void put_hex4( output_buffer& out, unsigned v )
{
   static constexpr char digits[] = "0123456789abcdef";
   const char text[ 6 ] = { '\\', 'u', digits[ ( v >> 12 ) & 15 ], digits[ ( v >> 8 ) & 15 ], digits[ ( v >> 4 ) & 15 ], digits[ v & 15 ] };
   out.put( std::string_view( text, 6 ) );
}

inline void write_string( output_buffer& out, std::string_view s )
{
   out.put( '"' );
   std::size_t run = 0;   // start of the bytes copied as they are
   for( std::size_t i = 0; i < s.size(); ) {
      const auto c = static_cast< unsigned char >( s[ i ] );
      if( c >= 0x20 && c < 0x80 && c != '"' && c != '\\' ) {
         ++i;
         continue;
      }
      if( c >= 0x80 ) {
         if( const std::size_t len = utf8_length( s, i ); len > 0 ) {
            // A genuine U+EF80..U+EFFF reads back as a raw byte: accepted (spec/json.md).
            i += len;
            continue;
         }
      }
      out.put( s.substr( run, i - run ) );
      switch( c ) {
         case '"':
            out.put( "\\\"" );
            break;
         case '\\':
            out.put( "\\\\" );
            break;
         case '\n':
            out.put( "\\n" );
            break;
         case '\r':
            out.put( "\\r" );
            break;
         case '\t':
            out.put( "\\t" );
            break;
         default:
            put_hex4( out, c < 0x80 ? c : private_byte_base + c );
            break;
      }
      ++i;
      run = i;
   }
   out.put( s.substr( run ) );
   out.put( '"' );
}

// Inverse of the raw-byte mapping, applied to strings read back.
inline void restore_raw_bytes( std::string& s )
{
   if( s.find( '\xEE' ) == std::string::npos ) {
      return;
   }
   std::string out;
   out.reserve( s.size() );
   for( std::size_t i = 0; i < s.size(); ++i ) {
      const auto c1 = static_cast< unsigned char >( i + 1 < s.size() ? s[ i + 1 ] : 0 );
      const auto c2 = static_cast< unsigned char >( i + 2 < s.size() ? s[ i + 2 ] : 0 );
      if( s[ i ] == '\xEE' && ( c1 == 0xBE || c1 == 0xBF ) && ( c2 & 0xC0 ) == 0x80 ) {
         // U+EF80..U+EFFF = EE BE 80..BF, EE BF 80..BF
         out += char( ( c1 == 0xBE ? 0x80 : 0xC0 ) + ( c2 & 0x3F ) );
         i += 2;
         continue;
      }
      out += s[ i ];
   }
   s = std::move( out );
}

inline const char* nonfinite_name( typed_value::tag t ) noexcept
{
   switch( t ) {
      case typed_value::tag::nan:
         return "nan";
      case typed_value::tag::pos_inf:
         return "inf";
      case typed_value::tag::neg_inf:
         return "-inf";
      default:
         return nullptr;
   }
}

// NaN and +-infinity (spec/json.md): the document's strings "nan", "inf", "-inf"
// (form name); for JSON Lines also NaN, 1e999, -1e999, which pandas and DuckDB
// read as numbers (polars refuses the line), or null, which every reader loads.
inline void write_nonfinite( output_buffer& out, typed_value::tag t, nonfinite_form form )
{
   const bool nan = t == typed_value::tag::nan;
   const bool negative = t == typed_value::tag::neg_inf;
   switch( form ) {
      case nonfinite_form::name:
         write_string( out, nonfinite_name( t ) );
         return;
      case nonfinite_form::overflow:
         out.put( nan ? "NaN" : negative ? "-1e999" : "1e999" );
         return;
      case nonfinite_form::null:
         out.put( "null" );
         return;
   }
}

inline void put_shortest( output_buffer& out, double v )
{
   char buffer[ 32 ];
   out.put( format_shortest( v, buffer ) );
}

inline void put_integer( output_buffer& out, std::int64_t v )
{
   const std::string text = std::to_string( v );
   out.put( text );
}

// A BOOLEAN cell "0" or "1" as false or true, in one 8-byte move (`to` has 8
// bytes to spare); nullptr, and nothing written, for any other cell.
inline char* put_boolean( char* to, const benchlog::detail::scanned_cell& cell, value_kind kind ) noexcept
{
   if( kind != value_kind::boolean || cell.kind != benchlog::detail::number_class::integer || cell.size != 1 || cell.data[ 0 ] > '1' ) {
      return nullptr;
   }
   const bool one = cell.data[ 0 ] == '1';
   std::memcpy( to, one ? "true\0\0\0\0" : "false\0\0\0", 8 );
   return to + ( one ? 4 : 5 );
}

// Writes the JSON value of a cell of the given kind. Returns true when the value
// does not give back the text (the caller then records the text).
inline bool write_cell( output_buffer& out, std::string_view text, value_kind kind, nonfinite_form form = nonfinite_form::name )
{
   if( text.empty() ) {
      out.put( "null" );
      return false;
   }
   switch( kind ) {
      case value_kind::text:
      case value_kind::unknown:
         write_string( out, text );
         return false;
      case value_kind::boolean:
         if( text.size() == 1 && ( text[ 0 ] == '0' || text[ 0 ] == '1' ) ) {
            out.put( text[ 0 ] == '1' ? std::string_view( "true" ) : std::string_view( "false" ) );
            return false;
         }
         if( text == "true" || text == "false" ) {
            out.put( text );
            return true;
         }
         write_string( out, text );
         return false;
      case value_kind::integer:
      case value_kind::enum_index:
      case value_kind::real: {
         const auto shape = benchlog::detail::shape_of( text );
         // JSON readers reject numbers beyond a double (1e999): those are written as "inf".
         const bool fits = !benchlog::detail::may_overflow( shape ) || std::isfinite( parse_double( text ).value_or( HUGE_VAL ) );
         if( shape.json && fits ) {
            if( shape.integer ) {
               if( text != "-0" ) {
                  out.put( text );
                  return kind == value_kind::real && shape.significant > 15;
               }
            }
            else if( kind == value_kind::real ) {
               out.put( text );
               // A double holds 15 significant digits for sure: beyond, a reader
               // that keeps only the double cannot give back the text.
               return shape.significant > 15;
            }
         }
         const typed_value v = interpret( text, kind );
         if( const char* name = nonfinite_name( v.t ) ) {
            write_nonfinite( out, v.t, form );
            return text != name;
         }
         if( v.t == typed_value::tag::integer ) {
            put_integer( out, v.i );
            return true;
         }
         if( v.t == typed_value::tag::real ) {
            if( std::isinf( v.r ) ) {
               write_nonfinite( out, v.r > 0 ? typed_value::tag::pos_inf : typed_value::tag::neg_inf, form );
            }
            else {
               put_shortest( out, v.r );
            }
            return true;
         }
         write_string( out, text );   // not of its type: kept as it is
         return false;
      }
   }
   write_string( out, text );
   return false;
}

// The member names of a run object: the property names, a repeated name
// (moveit_benchmark_suite lists "time" twice) as "<name> (2)", "<name> (3)", ...
inline std::vector< std::string > run_keys( const std::vector< property_decl >& properties )
{
   std::vector< std::string > keys;
   for( std::size_t k = 0; k < properties.size(); ++k ) {
      std::size_t seen = 1;
      for( std::size_t j = 0; j < k; ++j ) {
         seen += properties[ j ].name == properties[ k ].name ? 1 : 0;
      }
      keys.push_back( seen == 1 ? properties[ k ].name : properties[ k ].name + " (" + std::to_string( seen ) + ")" );
   }
   return keys;
}

}  // namespace benchlog::json::detail
