// Names, versions, units and colours as the report shows them.
#include "builder.hpp"

#include <cctype>
#include <iterator>

#include "text.hpp"

namespace benchlog::report::detail {

std::string h( std::string_view text )
{
   return escape( text );
}

std::string normalised( std::string name )
{
   std::replace( name.begin(), name.end(), ' ', '_' );
   return name;
}

// Digit-aware version order ("1.10" after "1.9"), as Planner Arena sorts versions.
bool version_less( const std::string& a, const std::string& b )
{
   std::size_t i = 0;
   std::size_t j = 0;
   const auto digit = []( char c ) { return c >= '0' && c <= '9'; };
   while( i < a.size() && j < b.size() ) {
      if( digit( a[ i ] ) && digit( b[ j ] ) ) {
         std::size_t ie = i;
         std::size_t je = j;
         while( ie < a.size() && digit( a[ ie ] ) ) {
            ++ie;
         }
         while( je < b.size() && digit( b[ je ] ) ) {
            ++je;
         }
         std::string na = a.substr( i, ie - i );
         std::string nb = b.substr( j, je - j );
         na.erase( 0, std::min( na.find_first_not_of( '0' ), na.size() - 1 ) );
         nb.erase( 0, std::min( nb.find_first_not_of( '0' ), nb.size() - 1 ) );
         if( na.size() != nb.size() ) {
            return na.size() < nb.size();
         }
         if( na != nb ) {
            return na < nb;
         }
         i = ie;
         j = je;
         continue;
      }
      if( a[ i ] != b[ j ] ) {
         return a[ i ] < b[ j ];
      }
      ++i;
      ++j;
   }
   return a.size() - i < b.size() - j;
}

std::string version_label( const std::string& version )
{
   if( version.empty() ) {
      return "(no version)";
   }
   // OMPL 1.5.0-1.5.2 release builds write "OMPL version " without a number.
   const std::string suffix = " version";
   if( version.size() > suffix.size() && version.compare( version.size() - suffix.size(), suffix.size(), suffix ) == 0 ) {
      return version + " (no number)";
   }
   return version;
}

std::string unit_suffix( const std::string& column )
{
   const std::string unit = attribute_unit( column );
   return unit.empty() ? std::string() : " (" + unit + ")";
}

// Colours of the status enum by meaning; other enums get a generic palette.
std::string category_colour( const std::string& description, std::size_t index )
{
   static const std::map< std::string, const char* > status = {
      { "exact solution", "#009E73" }, { "approximate solution", "#E69F00" }, { "timeout", "#56B4E9" },
      { "crash", "#D55E00" }, { "invalid start", "#CC79A7" }, { "invalid goal", "#882255" },
      { "unrecognized goal type", "#332288" }, { "unknown status", "#999999" }, { "aborted", "#AA4499" },
      { "infeasible", "#44AA99" }
   };
   static const char* const generic[] = { "#4477AA", "#EE6677", "#228833", "#CCBB44", "#66CCEE", "#AA3377", "#BBBBBB", "#332288" };
   std::string key = description;
   for( char& c : key ) {
      c = static_cast< char >( std::tolower( static_cast< unsigned char >( c ) ) );
   }
   const auto it = status.find( key );
   return it != status.end() ? it->second : generic[ index % std::size( generic ) ];
}


}  // namespace benchlog::report::detail
