#include "text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace benchlog::report::detail {

namespace {

// Length of the valid UTF-8 sequence starting at text[ i ], or 0 if it is invalid.
std::size_t utf8_sequence( std::string_view text, std::size_t i )
{
   const auto byte = [ & ]( std::size_t k ) { return static_cast< unsigned char >( text[ k ] ); };
   const unsigned char c = byte( i );
   if( c < 0x80 ) {
      return 1;
   }
   std::size_t length = 0;
   unsigned min = 0;
   unsigned code = 0;
   if( ( c & 0xE0 ) == 0xC0 ) {
      length = 2;
      min = 0x80;
      code = c & 0x1Fu;
   }
   else if( ( c & 0xF0 ) == 0xE0 ) {
      length = 3;
      min = 0x800;
      code = c & 0x0Fu;
   }
   else if( ( c & 0xF8 ) == 0xF0 ) {
      length = 4;
      min = 0x10000;
      code = c & 0x07u;
   }
   else {
      return 0;
   }
   if( i + length > text.size() ) {
      return 0;
   }
   for( std::size_t k = 1; k < length; ++k ) {
      if( ( byte( i + k ) & 0xC0 ) != 0x80 ) {
         return 0;
      }
      code = ( code << 6 ) | ( byte( i + k ) & 0x3Fu );
   }
   // Overlong forms, surrogates and code points beyond Unicode are not valid.
   if( code < min || code > 0x10FFFF || ( code >= 0xD800 && code <= 0xDFFF ) ) {
      return 0;
   }
   return length;
}

constexpr std::string_view replacement = "\xEF\xBF\xBD";

// Calls sink with each code point of text (a replacement character for each invalid byte).
template< typename Sink >
void for_each_char( std::string_view text, Sink&& sink )
{
   for( std::size_t i = 0; i < text.size(); ) {
      const std::size_t length = utf8_sequence( text, i );
      if( length == 0 ) {
         sink( replacement );
         ++i;
         continue;
      }
      sink( text.substr( i, length ) );
      i += length;
   }
}

void escape_char( std::string& out, std::string_view c )
{
   if( c.size() == 1 ) {
      const char ch = c[ 0 ];
      switch( ch ) {
         case '&':
            out += "&amp;";
            return;
         case '<':
            out += "&lt;";
            return;
         case '>':
            out += "&gt;";
            return;
         case '"':
            out += "&quot;";
            return;
         case '\'':
            out += "&#39;";
            return;
         case '\t':
         case '\n':
            out += ch;
            return;
         default:
            if( static_cast< unsigned char >( ch ) < 0x20 || ch == 0x7F ) {
               out += replacement;
               return;
            }
            out += ch;
            return;
      }
   }
   // C1 controls (U+0080..U+009F) are not allowed in XML 1.1 text and useless here.
   if( c.size() == 2 && static_cast< unsigned char >( c[ 0 ] ) == 0xC2 && static_cast< unsigned char >( c[ 1 ] ) < 0xA0 ) {
      out += replacement;
      return;
   }
   // Noncharacters U+FFFE and U+FFFF are not allowed in XML.
   if( c == "\xEF\xBF\xBE" || c == "\xEF\xBF\xBF" ) {
      out += replacement;
      return;
   }
   out += c;
}

}  // namespace

std::string escape( std::string_view text )
{
   std::string out;
   out.reserve( text.size() + text.size() / 8 );
   for_each_char( text, [ & ]( std::string_view c ) { escape_char( out, c ); } );
   return out;
}

std::string truncate( std::string_view text, std::size_t max_chars )
{
   const bool cut = display_length( text ) > max_chars;
   const std::size_t keep = cut ? ( max_chars > 0 ? max_chars - 1 : 0 ) : max_chars;
   std::string out;
   std::size_t count = 0;
   for_each_char( text, [ & ]( std::string_view c ) {
      if( count++ < keep ) {
         out += c;
      }
   } );
   if( cut ) {
      out += "\xE2\x80\xA6";  // …
   }
   return out;
}

std::size_t display_length( std::string_view text )
{
   std::size_t count = 0;
   for_each_char( text, [ & ]( std::string_view ) { ++count; } );
   return count;
}

std::string format_number( double value, int digits )
{
   if( std::isnan( value ) ) {
      return "nan";
   }
   if( std::isinf( value ) ) {
      return value > 0 ? "inf" : "-inf";
   }
   if( value == 0 ) {
      return "0";
   }
   char buffer[ 64 ];
   const double magnitude = std::fabs( value );
   if( magnitude >= 1e-4 && magnitude < 1e7 ) {
      // Fixed notation with `digits` significant digits, then trim the zeros.
      const int exponent = static_cast< int >( std::floor( std::log10( magnitude ) ) );
      const int decimals = std::max( 0, digits - 1 - exponent );
      std::snprintf( buffer, sizeof( buffer ), "%.*f", decimals, value );
      std::string s = buffer;
      if( s.find( '.' ) != std::string::npos ) {
         while( s.back() == '0' ) {
            s.pop_back();
         }
         if( s.back() == '.' ) {
            s.pop_back();
         }
      }
      return s;
   }
   std::snprintf( buffer, sizeof( buffer ), "%.*g", digits, value );
   return buffer;
}

std::string format_exact( double value )
{
   if( std::isnan( value ) ) {
      return "nan";
   }
   char buffer[ 64 ];
   std::snprintf( buffer, sizeof( buffer ), "%.17g", value );
   return buffer;
}

std::string planner_label( std::string_view name )
{
   for( std::string_view prefix : { std::string_view( "geometric_" ), std::string_view( "control_" ) } ) {
      if( name.substr( 0, prefix.size() ) == prefix && name.size() > prefix.size() ) {
         return std::string( name.substr( prefix.size() ) );
      }
   }
   return std::string( name );
}

std::string attribute_label( std::string_view column )
{
   std::string out( column );
   for( char& c : out ) {
      if( c == '_' ) {
         c = ' ';
      }
   }
   return out;
}

std::string attribute_unit( std::string_view column )
{
   std::string lower( column );
   for( char& c : lower ) {
      if( c >= 'A' && c <= 'Z' ) {
         c = static_cast< char >( c - 'A' + 'a' );
      }
   }
   if( lower.find( "memory" ) != std::string::npos ) {
      return "MB";
   }
   if( lower == "time" || lower.find( "_time" ) != std::string::npos || lower.find( "time_" ) != std::string::npos || lower.find( " time" ) != std::string::npos ) {
      return "s";
   }
   return "";
}

}  // namespace benchlog::report::detail
