#include "benchlog/reference_schema.hpp"

#include <algorithm>

namespace benchlog::reference_schema {

std::vector< const char* > column_names( const table& t, std::size_t from )
{
   std::vector< const char* > out;
   for( std::size_t i = from; i < t.size(); ++i ) {
      out.push_back( t[ i ].name );
   }
   return out;
}

std::string run_property_name( std::string_view column )
{
   std::string out( column );
   std::replace( out.begin(), out.end(), '_', ' ' );
   // Leading, trailing or doubled '_' would not survive as spaces.
   if( out.empty() || out.front() == ' ' || out.back() == ' ' || out.find( "  " ) != std::string::npos ) {
      return std::string( column );
   }
   return out;
}

std::string version_text( std::string_view library, std::string_view version )
{
   std::string out( library );
   out += ' ';
   out += version;
   return out;
}

version_parts parse_version_text( std::string_view text )
{
   const std::size_t space = text.rfind( ' ' );
   if( space == std::string_view::npos ) {
      return { std::string( text ), std::string() };
   }
   const std::string_view version = text.substr( space + 1 );
   return { std::string( text.substr( 0, space ) ), version == "version" ? std::string() : std::string( version ) };
}

}  // namespace benchlog::reference_schema
