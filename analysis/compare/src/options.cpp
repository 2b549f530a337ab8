// The direction table of OMPL's run attributes, thresholds and the option parsers.
#include <cmath>
#include <cstdlib>

#include "benchlog/compare.hpp"

namespace benchlog::compare {

namespace {

struct known_attribute {
   const char* column;
   direction better;
};

// OMPL's run properties (ompl::tools::Benchmark and the planners' own) whose better
// direction is clear. Graph sizes, iterations and collision checks are not here:
// more of them is neither better nor worse.
const known_attribute table[] = {
   { "solved", direction::higher_is_better },
   { "correct_solution", direction::higher_is_better },
   { "correct_solution_strict", direction::higher_is_better },
   { "valid_segment_fraction", direction::higher_is_better },
   { "solution_clearance", direction::higher_is_better },
   { "simplified_solution_clearance", direction::higher_is_better },
   { "success", direction::higher_is_better },
   { "time", direction::lower_is_better },
   { "total_time", direction::lower_is_better },
   { "simplification_time", direction::lower_is_better },
   { "approximate_solution", direction::lower_is_better },
   { "solution_difference", direction::lower_is_better },
   { "solution_length", direction::lower_is_better },
   { "simplified_solution_length", direction::lower_is_better },
   { "solution_smoothness", direction::lower_is_better },
   { "simplified_solution_smoothness", direction::lower_is_better },
   { "best_cost", direction::lower_is_better },
   { "memory", direction::lower_is_better },
};

std::string trimmed( const std::string& s )
{
   const auto b = s.find_first_not_of( " \t" );
   const auto e = s.find_last_not_of( " \t" );
   return b == std::string::npos ? std::string() : s.substr( b, e - b + 1 );
}

std::string normalised( std::string name )
{
   for( char& c : name ) {
      if( c == ' ' ) {
         c = '_';
      }
   }
   return name;
}

template< typename F >
void for_each_item( const std::string& text, F f )
{
   std::size_t start = 0;
   while( start <= text.size() ) {
      std::size_t end = text.find( ',', start );
      if( end == std::string::npos ) {
         end = text.size();
      }
      const std::string item = trimmed( text.substr( start, end - start ) );
      if( !item.empty() ) {
         const auto eq = item.find( '=' );
         if( eq == std::string::npos ) {
            throw compare_error( compare_error::kind::usage, "'" + item + "': expected NAME=VALUE" );
         }
         f( normalised( trimmed( item.substr( 0, eq ) ) ), trimmed( item.substr( eq + 1 ) ), item );
      }
      start = end + 1;
   }
}

}  // namespace

direction known_direction( const std::string& column )
{
   for( const auto& k : table ) {
      if( column == k.column ) {
         return k.better;
      }
   }
   return direction::none;
}

const char* direction_name( direction d )
{
   switch( d ) {
      case direction::lower_is_better:
         return "lower";
      case direction::higher_is_better:
         return "higher";
      case direction::none:
         break;
   }
   return "none";
}

const char* verdict_name( verdict v )
{
   switch( v ) {
      case verdict::regression:
         return "regression";
      case verdict::improvement:
         return "improvement";
      case verdict::within_threshold:
         return "within threshold";
      case verdict::no_change:
         return "no significant change";
      case verdict::not_enough_runs:
         return "not enough runs";
      case verdict::not_judged:
         return "not judged";
   }
   return "";
}

threshold threshold_for( const options& o, const std::string& attribute, bool rate )
{
   if( const auto it = o.thresholds.find( attribute ); it != o.thresholds.end() ) {
      return it->second;
   }
   if( rate ) {
      if( const auto it = o.thresholds.find( "rates" ); it != o.thresholds.end() ) {
         return it->second;
      }
      return { 0.05, true };
   }
   if( const auto it = o.thresholds.find( "default" ); it != o.thresholds.end() ) {
      return it->second;
   }
   return { 0.10, false };
}

void parse_thresholds( const std::string& text, options& o )
{
   for_each_item( text, [ & ]( const std::string& name, const std::string& value, const std::string& item ) {
      threshold t;
      std::string number = value;
      if( number.size() > 2 && number.compare( number.size() - 2, 2, "pt" ) == 0 ) {
         t.points = true;
         number.resize( number.size() - 2 );
      }
      else if( !number.empty() && number.back() == '%' ) {
         number.pop_back();
      }
      else {
         throw compare_error( compare_error::kind::usage, "--threshold '" + item + "': give the value in % (relative change) or pt (points of a rate), e.g. time=10%,solved=5pt" );
      }
      char* end = nullptr;
      const double v = std::strtod( number.c_str(), &end );
      if( number.empty() || end != number.c_str() + number.size() || !std::isfinite( v ) || v < 0 ) {
         throw compare_error( compare_error::kind::usage, "--threshold '" + item + "': not a number" );
      }
      t.value = v / 100;
      o.thresholds[ name ] = t;
   } );
}

void parse_directions( const std::string& text, options& o )
{
   for_each_item( text, [ & ]( const std::string& name, const std::string& value, const std::string& item ) {
      if( value == "lower" ) {
         o.directions[ name ] = direction::lower_is_better;
      }
      else if( value == "higher" ) {
         o.directions[ name ] = direction::higher_is_better;
      }
      else if( value == "none" ) {
         o.directions[ name ] = direction::none;
      }
      else {
         throw compare_error( compare_error::kind::usage, "--direction '" + item + "': lower, higher or none" );
      }
   } );
}

std::pair< std::string, std::string > parse_condition( const std::string& text )
{
   const auto eq = text.find( '=' );
   if( eq == std::string::npos || eq == 0 ) {
      throw compare_error( compare_error::kind::usage, "'" + text + "': expected COLUMN=VALUE (an experiments column, e.g. version=OMPL 1.5.2)" );
   }
   return { trimmed( text.substr( 0, eq ) ), text.substr( eq + 1 ) };
}

}  // namespace benchlog::compare
