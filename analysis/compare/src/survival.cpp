#include "benchlog/compare/survival.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "benchlog/compare/distributions.hpp"

namespace benchlog::compare {

namespace {

constexpr double nan = std::numeric_limits< double >::quiet_NaN();

bool by_time( const observation& a, const observation& b )
{
   return a.time < b.time;
}

// survival:::findq for p = 0.5: x = (0, times), y = the cumulative distribution
// (0, 1 - S), NaN where unknown; duplicates of y dropped, NaN pairs ignored.
double find_quantile( const std::vector< double >& times, const std::vector< double >& survival, double p )
{
   const double tol = std::sqrt( std::numeric_limits< double >::epsilon() );
   std::vector< double > x{ 0 };
   std::vector< double > y{ 0 };
   x.insert( x.end(), times.begin(), times.end() );
   for( double s : survival ) {
      y.push_back( 1 - s );
   }
   double y_max = -1;
   for( double v : y ) {
      if( !std::isnan( v ) ) {
         y_max = std::max( y_max, v );
      }
   }
   if( y_max < p ) {
      return nan;
   }
   const double x_max = x.back();
   // duplicated(): keep the first of each value (NaN equals NaN there).
   std::vector< double > dx;
   std::vector< double > dy;
   bool seen_nan = false;
   std::set< double > seen;
   for( std::size_t i = 0; i < y.size(); ++i ) {
      bool dup = false;
      if( std::isnan( y[ i ] ) ) {
         dup = seen_nan;
         seen_nan = true;
      }
      else {
         dup = !seen.insert( y[ i ] ).second;
      }
      if( !dup ) {
         dx.push_back( x[ i ] );
         dy.push_back( y[ i ] );
      }
   }
   // approx(y + shift, 1:n, p, "constant", f = 1): over the known values sorted by
   // y (the upper band need not be monotone), the index at p, or of the first value
   // above p; NaN outside their range.
   std::vector< std::pair< double, std::size_t > > known;
   for( std::size_t i = 0; i < dy.size(); ++i ) {
      if( !std::isnan( dy[ i ] ) ) {
         known.emplace_back( dy[ i ], i );
      }
   }
   std::stable_sort( known.begin(), known.end(), []( const auto& a, const auto& b ) { return a.first < b.first; } );
   const auto first_reaching = [ & ]( double shift ) -> long {
      if( known.empty() || p < known.front().first + shift || p > known.back().first + shift ) {
         return -1;
      }
      for( const auto& [ v, i ] : known ) {
         if( v + shift >= p ) {
            return static_cast< long >( i );
         }
      }
      return -1;
   };
   const long i1 = first_reaching( tol );
   const long i2 = first_reaching( -tol );
   double q = i1 >= 0 && i2 >= 0 ? ( dx[ static_cast< std::size_t >( i1 ) ] + dx[ static_cast< std::size_t >( i2 ) ] ) / 2 : nan;
   if( !std::isnan( dy.back() ) && std::abs( p - dy.back() ) < tol && i1 >= 0 ) {
      q = ( dx[ static_cast< std::size_t >( i1 ) ] + x_max ) / 2;
   }
   return q;
}

}  // namespace

km_curve kaplan_meier( std::vector< observation > sample, double confidence )
{
   std::sort( sample.begin(), sample.end(), by_time );
   const double z = two_sided_z( 1 - confidence );
   km_curve c;
   c.n = sample.size();
   double at_risk = static_cast< double >( sample.size() );
   double s = 1;
   double greenwood = 0;
   for( std::size_t i = 0; i < sample.size(); ) {
      std::size_t j = i;
      double events = 0;
      while( j < sample.size() && sample[ j ].time == sample[ i ].time ) {
         events += sample[ j ].event ? 1 : 0;
         ++j;
      }
      if( events > 0 ) {
         s *= ( at_risk - events ) / at_risk;   // as survfit: (n - d) / n
         greenwood += at_risk > events ? events / ( at_risk * ( at_risk - events ) ) : std::numeric_limits< double >::infinity();
      }
      const double se = std::sqrt( greenwood );
      c.time.push_back( sample[ i ].time );
      c.at_risk.push_back( at_risk );
      c.events.push_back( events );
      c.survival.push_back( s );
      c.std_err.push_back( se );
      if( s > 0 ) {
         c.lower.push_back( std::exp( std::log( s ) - z * se ) );
         c.upper.push_back( std::min( 1.0, std::exp( std::log( s ) + z * se ) ) );
      }
      else {
         c.lower.push_back( nan );
         c.upper.push_back( nan );
      }
      at_risk -= static_cast< double >( j - i );
      i = j;
   }
   return c;
}

median_estimate km_median( const km_curve& curve )
{
   // The lower survival band reaches 0.5 first: it gives the low end of the median.
   return { find_quantile( curve.time, curve.survival, 0.5 ), find_quantile( curve.time, curve.lower, 0.5 ), find_quantile( curve.time, curve.upper, 0.5 ) };
}

double restricted_mean( const km_curve& curve, double limit )
{
   double area = 0;
   double t = 0;
   double s = 1;
   for( std::size_t i = 0; i < curve.time.size() && curve.time[ i ] < limit; ++i ) {
      area += s * ( curve.time[ i ] - t );
      t = curve.time[ i ];
      s = curve.survival[ i ];
   }
   return area + s * std::max( 0.0, limit - t );
}

double logrank_result::z() const
{
   return variance > 0 ? ( observed - expected ) / std::sqrt( variance ) : 0.0;
}

logrank_result logrank( const std::vector< observation >& sample1, const std::vector< observation >& sample2 )
{
   struct tagged {
      double time;
      bool event;
      bool second;
   };
   std::vector< tagged > all;
   all.reserve( sample1.size() + sample2.size() );
   for( const auto& o : sample1 ) {
      all.push_back( { o.time, o.event, false } );
   }
   for( const auto& o : sample2 ) {
      all.push_back( { o.time, o.event, true } );
   }
   std::sort( all.begin(), all.end(), []( const tagged& a, const tagged& b ) { return a.time < b.time; } );
   double n = static_cast< double >( all.size() );
   double n2 = static_cast< double >( sample2.size() );
   logrank_result r;
   for( std::size_t i = 0; i < all.size(); ) {
      std::size_t j = i;
      double d = 0;
      double d2 = 0;
      double leaving2 = 0;
      while( j < all.size() && all[ j ].time == all[ i ].time ) {
         d += all[ j ].event ? 1 : 0;
         d2 += all[ j ].event && all[ j ].second ? 1 : 0;
         leaving2 += all[ j ].second ? 1 : 0;
         ++j;
      }
      if( d > 0 ) {
         r.observed += d2;
         r.expected += d * n2 / n;
         if( n > 1 ) {
            r.variance += d * ( n2 / n ) * ( 1 - n2 / n ) * ( n - d ) / ( n - 1 );
         }
         r.total_events += d;
      }
      n -= static_cast< double >( j - i );
      n2 -= leaving2;
      i = j;
   }
   if( r.variance > 0 ) {
      r.chi_square = ( r.observed - r.expected ) * ( r.observed - r.expected ) / r.variance;
      r.p = chi_square_1_sf( r.chi_square );
   }
   return r;
}

}  // namespace benchlog::compare
