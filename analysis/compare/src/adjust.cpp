#include "benchlog/compare/adjust.hpp"

#include <algorithm>
#include <numeric>

namespace benchlog::compare {

std::vector< double > adjust_p_values( const std::vector< double >& p, correction method )
{
   const std::size_t n = p.size();
   std::vector< double > out( p );
   if( n == 0 || method == correction::none ) {
      return out;
   }
   std::vector< std::size_t > order( n );
   std::iota( order.begin(), order.end(), 0 );
   const double m = static_cast< double >( n );
   if( method == correction::holm ) {
      // Ascending: adjusted_i = max over j <= i of (m - j) p_(j), capped at 1.
      std::stable_sort( order.begin(), order.end(), [ & ]( std::size_t a, std::size_t b ) { return p[ a ] < p[ b ]; } );
      double running = 0;
      for( std::size_t k = 0; k < n; ++k ) {
         running = std::max( running, std::min( 1.0, ( m - static_cast< double >( k ) ) * p[ order[ k ] ] ) );
         out[ order[ k ] ] = running;
      }
      return out;
   }
   // BH, descending: adjusted_i = min over j >= i of m / j p_(j).
   std::stable_sort( order.begin(), order.end(), [ & ]( std::size_t a, std::size_t b ) { return p[ a ] > p[ b ]; } );
   double running = 1;
   for( std::size_t k = 0; k < n; ++k ) {
      const double rank = m - static_cast< double >( k );
      running = std::min( running, std::min( 1.0, m / rank * p[ order[ k ] ] ) );
      out[ order[ k ] ] = running;
   }
   return out;
}

}  // namespace benchlog::compare
