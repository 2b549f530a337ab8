#include "benchlog/columns.hpp"

namespace benchlog {

// As ompl_benchmark_statistics: "_".join(words) for runs and progress.
std::string run_column_name( std::string_view name )
{
   std::string out;
   bool pending = false;
   for( char c : name ) {
      if( c == ' ' || c == '\t' ) {
         pending = !out.empty();
         continue;
      }
      if( pending ) {
         out += '_';
         pending = false;
      }
      out += c;
   }
   return out;
}

// As ompl_benchmark_statistics: "".join(words).replace("-", "_") for experiments.
std::string experiment_column_name( std::string_view name )
{
   std::string out;
   for( char c : name ) {
      if( c == ' ' || c == '\t' ) {
         continue;
      }
      out += c == '-' ? '_' : c;
   }
   return out;
}

}  // namespace benchlog
