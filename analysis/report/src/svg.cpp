#include "svg.hpp"

#include <cmath>
#include <cstdio>

#include "text.hpp"

namespace benchlog::report::detail {

std::string coordinate( double value )
{
   if( !std::isfinite( value ) ) {
      return "0";
   }
   char buffer[ 32 ];
   std::snprintf( buffer, sizeof( buffer ), "%.2f", value );
   std::string s = buffer;
   while( s.back() == '0' ) {
      s.pop_back();
   }
   if( s.back() == '.' ) {
      s.pop_back();
   }
   if( s == "-0" ) {
      s = "0";
   }
   return s;
}

path_data& path_data::move( double x, double y )
{
   m_data += 'M';
   m_data += coordinate( x );
   m_data += ' ';
   m_data += coordinate( y );
   return *this;
}

path_data& path_data::line( double x, double y )
{
   m_data += 'L';
   m_data += coordinate( x );
   m_data += ' ';
   m_data += coordinate( y );
   return *this;
}

path_data& path_data::close()
{
   m_data += 'Z';
   return *this;
}

svg_writer::svg_writer( double width, double height, std::string_view label )
{
   m_out += "<svg xmlns=\"http://www.w3.org/2000/svg\" role=\"img\"";
   const attribute attrs[] = { { "width", width }, { "height", height }, { "viewBox", "0 0 " + coordinate( width ) + ' ' + coordinate( height ) }, { "aria-label", label } };
   write_attributes( std::begin( attrs ), std::end( attrs ) );
   m_out += '>';
   m_open.emplace_back( "svg" );
}

void svg_writer::write_attributes( const attribute* begin, const attribute* end )
{
   for( const attribute* a = begin; a != end; ++a ) {
      m_out += ' ';
      m_out += a->name;
      m_out += "=\"";
      m_out += escape( a->value );
      m_out += '"';
   }
}

svg_writer& svg_writer::open( std::string_view tag, attributes attrs )
{
   m_out += '<';
   m_out += tag;
   write_attributes( attrs.begin(), attrs.end() );
   m_out += '>';
   m_open.emplace_back( tag );
   return *this;
}

svg_writer& svg_writer::close()
{
   if( m_open.size() > 1 ) {
      m_out += "</";
      m_out += m_open.back();
      m_out += '>';
      m_open.pop_back();
   }
   return *this;
}

svg_writer& svg_writer::element( std::string_view tag, attributes attrs )
{
   m_out += '<';
   m_out += tag;
   write_attributes( attrs.begin(), attrs.end() );
   m_out += "/>";
   return *this;
}

svg_writer& svg_writer::element( std::string_view tag, const std::vector< attribute >& attrs )
{
   m_out += '<';
   m_out += tag;
   write_attributes( attrs.data(), attrs.data() + attrs.size() );
   m_out += "/>";
   return *this;
}

svg_writer& svg_writer::text( double x, double y, std::string_view content, attributes attrs )
{
   m_out += "<text";
   const attribute position[] = { { "x", x }, { "y", y } };
   write_attributes( std::begin( position ), std::end( position ) );
   write_attributes( attrs.begin(), attrs.end() );
   m_out += '>';
   m_out += escape( content );
   m_out += "</text>";
   return *this;
}

svg_writer& svg_writer::tooltip( std::string_view content )
{
   m_out += "<title>";
   m_out += escape( content );
   m_out += "</title>";
   return *this;
}

std::string svg_writer::finish()
{
   while( !m_open.empty() ) {
      m_out += "</";
      m_out += m_open.back();
      m_out += '>';
      m_open.pop_back();
   }
   return std::move( m_out );
}

}  // namespace benchlog::report::detail
