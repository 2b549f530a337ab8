// A small SVG writer: elements with escaped attributes and text, compact coordinates.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace benchlog::report::detail {

// A coordinate or length with at most two decimals ("12.5", "3").
std::string coordinate( double value );

struct attribute {
   attribute( std::string_view n, std::string_view v ) : name( n ), value( v ) {}
   attribute( std::string_view n, const std::string& v ) : name( n ), value( v ) {}
   attribute( std::string_view n, const char* v ) : name( n ), value( v ) {}
   attribute( std::string_view n, double v ) : name( n ), value( coordinate( v ) ) {}
   attribute( std::string_view n, int v ) : name( n ), value( std::to_string( v ) ) {}

   std::string_view name;  // always a literal of the writer's callers
   std::string value;      // escaped when written
};

using attributes = std::initializer_list< attribute >;

// Path data built from absolute commands.
class path_data {
public:
   path_data& move( double x, double y );
   path_data& line( double x, double y );
   path_data& close();
   [[nodiscard]] bool empty() const { return m_data.empty(); }
   [[nodiscard]] const std::string& str() const { return m_data; }

private:
   std::string m_data;
};

class svg_writer {
public:
   // `label` is the accessible name of the figure (role="img" aria-label).
   svg_writer( double width, double height, std::string_view label );

   svg_writer& open( std::string_view tag, attributes attrs = {} );
   svg_writer& close();
   svg_writer& element( std::string_view tag, attributes attrs );
   svg_writer& element( std::string_view tag, const std::vector< attribute >& attrs );
   // <text> with escaped content.
   svg_writer& text( double x, double y, std::string_view content, attributes attrs = {} );
   // A <title> child: the tooltip browsers show on hover (no script needed).
   svg_writer& tooltip( std::string_view content );

   // Closes every open element and returns the markup.
   [[nodiscard]] std::string finish();

private:
   void write_attributes( const attribute* begin, const attribute* end );

   std::string m_out;
   std::vector< std::string > m_open;
};

}  // namespace benchlog::report::detail
