#include "downloads.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "svg.hpp"
#include "text.hpp"

namespace benchlog::report::detail {

const char* const svg_style = "svg .axis text { fill: #444; font-size: 11px; }\nsvg .axis-label { fill: #222; font-size: 12px; }\n";

namespace {

constexpr std::string_view svg_font = " font-family=\"DejaVu Sans, Liberation Sans, Arial, sans-serif\" font-size=\"12\"";

// The value of attribute `name` in the root tag of an <svg> string (0 if absent).
double root_number( std::string_view svg, std::string_view name )
{
   const std::string_view root = svg.substr( 0, svg.find( '>' ) );
   const std::string key = " " + std::string( name ) + "=\"";
   const auto at = root.find( key );
   if( at == std::string_view::npos ) {
      return 0;
   }
   return std::strtod( std::string( root.substr( at + key.size() ) ).c_str(), nullptr );
}

}  // namespace

std::string csv_cell( std::string_view text )
{
   std::string t( text );
   if( !t.empty() && t[ 0 ] != '\0' && std::strchr( "=+-@\t\r", t[ 0 ] ) != nullptr ) {
      char* end = nullptr;
      std::strtod( t.c_str(), &end );
      const bool number = ( t[ 0 ] == '-' || t[ 0 ] == '+' ) && t.size() > 1 && end == t.c_str() + t.size();
      if( !number ) {
         t.insert( 0, 1, '\'' );
      }
   }
   if( t.find_first_of( ",\"\r\n" ) == std::string::npos ) {
      return t;
   }
   std::string out = "\"";
   for( char c : t ) {
      out += c;
      if( c == '"' ) {
         out += '"';
      }
   }
   return out + '"';
}

std::string csv_number( double value )
{
   if( std::isnan( value ) ) {
      return "NaN";
   }
   if( std::isinf( value ) ) {
      return value > 0 ? "inf" : "-inf";
   }
   char buffer[ 32 ];
   const auto end = std::to_chars( buffer, buffer + sizeof( buffer ), value ).ptr;
   return std::string( buffer, end );
}

std::string csv_row( const std::vector< std::string >& cells )
{
   std::string out;
   for( std::size_t i = 0; i < cells.size(); ++i ) {
      out += ( i ? "," : "" ) + csv_cell( cells[ i ] );
   }
   return out + '\n';
}

std::string standalone_svg( std::string_view svg, std::string_view title )
{
   const auto root_end = svg.find( '>' );
   if( svg.substr( 0, 4 ) != "<svg" || root_end == std::string_view::npos ) {
      return std::string( svg );
   }
   std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg";
   out += svg_font;
   out += svg.substr( 4, root_end + 1 - 4 );
   out += "<title>" + escape( title ) + "</title><style>" + svg_style + "</style>";
   out += svg.substr( root_end + 1 );
   // Attributes in ' (escape() writes every ' and " of a value as an entity, so each " is a
   // delimiter): a data: URI keeps ' as it is, but needs three bytes for ".
   std::replace( out.begin(), out.end(), '"', '\'' );
   return out + '\n';
}

std::string stack_svgs( const std::vector< std::string >& svgs )
{
   double width = 0;
   double height = 0;
   std::string inner;
   for( const auto& s : svgs ) {
      width = std::max( width, root_number( s, "width" ) );
      inner += "<svg y=\"" + coordinate( height ) + "\"" + s.substr( 4 );
      height += root_number( s, "height" );
   }
   return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + coordinate( width ) + "\" height=\"" + coordinate( height ) + "\" viewBox=\"0 0 " + coordinate( width ) + ' ' + coordinate( height ) + "\">" + inner + "</svg>";
}

std::string data_uri( std::string_view media_type, std::string_view content )
{
   static const char* const hex = "0123456789ABCDEF";
   std::string out = "data:" + std::string( media_type ) + ",";
   out.reserve( out.size() + content.size() * 5 / 4 );
   for( unsigned char c : content ) {
      const bool plain = ( c >= 'a' && c <= 'z' ) || ( c >= 'A' && c <= 'Z' ) || ( c >= '0' && c <= '9' ) || ( c != 0 && std::strchr( "-._~!$'()*+,;=:@/?", c ) != nullptr );
      if( plain ) {
         out += static_cast< char >( c );
      }
      else {
         out += '%';
         out += hex[ c >> 4 ];
         out += hex[ c & 15 ];
      }
   }
   return out;
}

std::string file_name_part( std::string_view text )
{
   std::string out;
   for( char c : text ) {
      const bool keep = ( c >= 'a' && c <= 'z' ) || ( c >= 'A' && c <= 'Z' ) || ( c >= '0' && c <= '9' ) || c == '.' || c == '_' || c == '-';
      if( keep ) {
         out += c;
      }
      else if( out.empty() || out.back() != '_' ) {
         out += '_';
      }
      if( out.size() >= 60 ) {
         break;
      }
   }
   while( !out.empty() && out.front() == '.' ) {
      out.erase( 0, 1 );
   }
   return out.empty() ? "_" : out;
}

std::string download_links( const std::string& experiment, const std::string& attribute, const std::string& plot, const std::string& title, const std::string& svg, const std::string& csv )
{
   const std::string name = file_name_part( experiment ) + "-" + file_name_part( attribute ) + "-" + file_name_part( plot );
   return "<p class=\"downloads\"><a download=\"" + escape( name ) + ".svg\" href=\"" + data_uri( "image/svg+xml", standalone_svg( svg, title ) ) + "\">SVG</a> <a download=\"" + escape( name ) + ".csv\" href=\"" +
          data_uri( "text/csv;charset=utf-8", csv ) + "\">CSV</a></p>";
}

}  // namespace benchlog::report::detail
