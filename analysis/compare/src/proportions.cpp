#include "benchlog/compare/proportions.hpp"

#include <algorithm>
#include <cmath>

#include "benchlog/compare/distributions.hpp"

namespace benchlog::compare {

interval wilson_interval( std::uint64_t x, std::uint64_t n, double confidence )
{
   if( n == 0 ) {
      return { 0, 1 };
   }
   const double z = two_sided_z( 1 - confidence );
   const double nn = static_cast< double >( n );
   const double p = static_cast< double >( x ) / nn;
   const double z2 = z * z;
   const double centre = ( p + z2 / ( 2 * nn ) ) / ( 1 + z2 / nn );
   const double half = z / ( 1 + z2 / nn ) * std::sqrt( p * ( 1 - p ) / nn + z2 / ( 4 * nn * nn ) );
   return { std::max( 0.0, centre - half ), std::min( 1.0, centre + half ) };
}

proportion_difference newcombe_difference( std::uint64_t x1, std::uint64_t n1, std::uint64_t x2, std::uint64_t n2, double confidence )
{
   const double p1 = n1 > 0 ? static_cast< double >( x1 ) / static_cast< double >( n1 ) : 0;
   const double p2 = n2 > 0 ? static_cast< double >( x2 ) / static_cast< double >( n2 ) : 0;
   const interval w1 = wilson_interval( x1, n1, confidence );
   const interval w2 = wilson_interval( x2, n2, confidence );
   proportion_difference out;
   out.difference = p2 - p1;
   out.ci.low = out.difference - std::sqrt( ( p2 - w2.low ) * ( p2 - w2.low ) + ( w1.high - p1 ) * ( w1.high - p1 ) );
   out.ci.high = out.difference + std::sqrt( ( w2.high - p2 ) * ( w2.high - p2 ) + ( p1 - w1.low ) * ( p1 - w1.low ) );
   return out;
}

double fisher_exact( std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t d )
{
   // Table [[a, b], [c, d]]: a ~ hypergeometric with row 1 total r1, column 1 total c1.
   const double r1 = static_cast< double >( a + b );
   const double r2 = static_cast< double >( c + d );
   const double c1 = static_cast< double >( a + c );
   const double n = r1 + r2;
   if( r1 == 0 || r2 == 0 || c1 == 0 || c1 == n ) {
      return 1.0;
   }
   const auto log_choose = []( double nn, double k ) { return std::lgamma( nn + 1 ) - std::lgamma( k + 1 ) - std::lgamma( nn - k + 1 ); };
   const double log_total = log_choose( n, c1 );
   const auto log_p = [ & ]( double x ) { return log_choose( r1, x ) + log_choose( r2, c1 - x ) - log_total; };
   const double lo = std::max( 0.0, c1 - r2 );
   const double hi = std::min( r1, c1 );
   const double observed = log_p( static_cast< double >( a ) );
   // Relative tolerance as scipy's (1 + 1e-7), in log space.
   const double limit = observed + std::log1p( 1e-7 );
   double p = 0;
   for( double x = lo; x <= hi; x += 1 ) {
      const double lp = log_p( x );
      if( lp <= limit ) {
         p += std::exp( lp );
      }
   }
   return std::min( 1.0, p );
}

}  // namespace benchlog::compare
