#include "statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace benchlog::report::detail {

double quantile_sorted( const std::vector< double >& sorted, double p )
{
   if( sorted.empty() ) {
      return std::numeric_limits< double >::quiet_NaN();
   }
   const double h = static_cast< double >( sorted.size() - 1 ) * p;
   const auto low = static_cast< std::size_t >( std::floor( h ) );
   const std::size_t high = std::min( low + 1, sorted.size() - 1 );
   return sorted[ low ] + ( h - static_cast< double >( low ) ) * ( sorted[ high ] - sorted[ low ] );
}

box_summary summarise( std::vector< double >& values )
{
   box_summary s;
   s.n = values.size();
   if( values.empty() ) {
      return s;
   }
   std::sort( values.begin(), values.end() );
   s.min = values.front();
   s.max = values.back();
   s.q1 = quantile_sorted( values, 0.25 );
   s.median = quantile_sorted( values, 0.5 );
   s.q3 = quantile_sorted( values, 0.75 );
   const double reach = 1.5 * ( s.q3 - s.q1 );
   s.whisker_low = *std::lower_bound( values.begin(), values.end(), s.q1 - reach );
   s.whisker_high = *( std::upper_bound( values.begin(), values.end(), s.q3 + reach ) - 1 );
   double sum = 0;
   for( double v : values ) {
      sum += v;
   }
   s.mean = sum / static_cast< double >( values.size() );
   return s;
}

void moments::add( double x )
{
   ++n;
   const double delta = x - mean;
   mean += delta / static_cast< double >( n );
   m2 += delta * ( x - mean );
}

mean_interval moments::interval() const
{
   mean_interval out;
   out.n = n;
   out.mean = n > 0 ? mean : std::numeric_limits< double >::quiet_NaN();
   if( n < 2 ) {
      out.half_width = std::numeric_limits< double >::quiet_NaN();
      return out;
   }
   const double sd = std::sqrt( m2 / static_cast< double >( n - 1 ) );
   out.half_width = t_quantile_975( n - 1 ) * sd / std::sqrt( static_cast< double >( n ) );
   return out;
}

mean_interval mean_with_interval( const std::vector< double >& values )
{
   moments m;
   for( double v : values ) {
      m.add( v );
   }
   return m.interval();
}

double t_quantile_975( std::size_t dof )
{
   // Exact table for small samples, where the correction matters most.
   static constexpr double table[] = {
      12.706204736, 4.302652730, 3.182446305, 2.776445105, 2.570581836, 2.446911851, 2.364624252,
      2.306004135, 2.262157163, 2.228138852, 2.200985160, 2.178812830, 2.160368656, 2.144786688,
      2.131449546, 2.119905299, 2.109815578, 2.100922040, 2.093024054, 2.085963447, 2.079613845,
      2.073873068, 2.068657610, 2.063898562, 2.059538553, 2.055529439, 2.051830516, 2.048407142,
      2.045229642, 2.042272456
   };
   if( dof == 0 ) {
      return std::numeric_limits< double >::quiet_NaN();
   }
   if( dof <= std::size( table ) ) {
      return table[ dof - 1 ];
   }
   // Cornish-Fisher expansion around the normal quantile (error < 1e-6 for dof > 30).
   const double z = 1.959963984540054;
   const double v = static_cast< double >( dof );
   const double z3 = z * z * z;
   const double z5 = z3 * z * z;
   const double z7 = z5 * z * z;
   return z + ( z3 + z ) / ( 4 * v ) + ( 5 * z5 + 16 * z3 + 3 * z ) / ( 96 * v * v ) + ( 3 * z7 + 19 * z5 + 17 * z3 - 15 * z ) / ( 384 * v * v * v );
}

bool is_usable( double value )
{
   return std::isfinite( value ) && std::fabs( value ) < 1.7e308;
}

}  // namespace benchlog::report::detail
