#include "benchlog/compare/power.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "benchlog/compare/distributions.hpp"
#include "benchlog/compare/ranks.hpp"
#include "benchlog/compare/survival.hpp"

namespace benchlog::compare {

namespace {

constexpr double infinity = std::numeric_limits< double >::infinity();
// The plug-in reference is thinned to this many runs (evenly over the sorted runs,
// so the distribution is kept): the search for a detectable change stays fast on
// 100,000 runs.
constexpr std::size_t reference_limit = 2000;

template< typename T, typename Less >
std::vector< T > thinned( std::vector< T > v, Less less )
{
   if( v.size() <= reference_limit ) {
      return v;
   }
   std::sort( v.begin(), v.end(), less );
   std::vector< T > out;
   out.reserve( reference_limit );
   for( std::size_t i = 0; i < reference_limit; ++i ) {
      out.push_back( v[ ( 2 * i + 1 ) * v.size() / ( 2 * reference_limit ) ] );
   }
   return out;
}

double size_scale( std::size_t reference, std::size_t n1, std::size_t n2 )
{
   // z grows as sqrt(n1 n2 / (n1 + n2)); the reference compares N with N: sqrt(N / 2).
   const double a = static_cast< double >( n1 );
   const double b = static_cast< double >( n2 );
   return a + b > 0 ? std::sqrt( a * b / ( a + b ) ) / std::sqrt( static_cast< double >( reference ) / 2 ) : 0.0;
}

double target_z( double alpha, double power )
{
   return two_sided_z( alpha ) + normal_quantile( power );
}

std::size_t ceil_runs( double n )
{
   if( !std::isfinite( n ) || n > 1e9 ) {
      return 0;  // never
   }
   return static_cast< std::size_t >( std::max( 2.0, std::ceil( n ) ) );
}

// Bisection on a monotone noncentrality in [lo, hi] for |delta| = target.
template< typename F >
double solve_increasing( F delta, double lo, double hi, double target )
{
   if( std::abs( delta( hi ) ) < target ) {
      return infinity;
   }
   for( int i = 0; i < 30; ++i ) {
      const double mid = ( lo + hi ) / 2;
      if( std::abs( delta( mid ) ) >= target ) {
         hi = mid;
      }
      else {
         lo = mid;
      }
   }
   return hi;
}

double logrank_reference_z( const std::vector< timed_run >& reference, double factor )
{
   std::vector< observation > a;
   std::vector< observation > b;
   a.reserve( reference.size() );
   b.reserve( reference.size() );
   for( const auto& r : reference ) {
      a.push_back( { r.time, r.solved } );
      const double t = r.time * factor;
      if( r.solved && t <= r.limit ) {
         b.push_back( { t, true } );
      }
      else {
         b.push_back( { r.solved ? r.limit : r.time, false } );
      }
   }
   return logrank( a, b ).z();
}

// z of the Mann-Whitney test (no continuity correction) between a sorted sample
// and its copy shifted by `shift`, in O(N): U by two pointers, ties by a merge.
double rank_reference_z( const std::vector< double >& sorted, double shift )
{
   const std::size_t n = sorted.size();
   std::vector< double > b( sorted );
   for( double& v : b ) {
      v += shift;
   }
   double u = 0;
   std::size_t lo = 0;
   std::size_t hi = 0;
   for( double v : b ) {
      while( lo < n && sorted[ lo ] < v ) {
         ++lo;
      }
      hi = std::max( hi, lo );
      while( hi < n && sorted[ hi ] == v ) {
         ++hi;
      }
      u += static_cast< double >( lo ) + static_cast< double >( hi - lo ) / 2;
   }
   std::vector< double > all( 2 * n );
   std::merge( sorted.begin(), sorted.end(), b.begin(), b.end(), all.begin() );
   const double m = static_cast< double >( n );
   const double sigma = u_sigma_sorted( all, n, n );
   return sigma > 0 ? ( u - m * m / 2 ) / sigma : 0.0;
}

std::vector< double > sorted_reference( const std::vector< double >& reference )
{
   std::vector< double > ref = thinned( reference, std::less< double >() );
   std::sort( ref.begin(), ref.end() );
   return ref;
}

}  // namespace

double power_from_noncentrality( double delta, double alpha )
{
   const double z = two_sided_z( alpha );
   return normal_cdf( std::abs( delta ) - z ) + normal_cdf( -std::abs( delta ) - z );
}

double logrank_noncentrality( const std::vector< timed_run >& reference, double factor, std::size_t n1, std::size_t n2 )
{
   const auto ref = thinned( reference, []( const timed_run& a, const timed_run& b ) { return a.time < b.time; } );
   return ref.empty() ? 0.0 : logrank_reference_z( ref, factor ) * size_scale( ref.size(), n1, n2 );
}

double rank_noncentrality( const std::vector< double >& reference, double shift, std::size_t n1, std::size_t n2 )
{
   const auto ref = sorted_reference( reference );
   return ref.empty() ? 0.0 : rank_reference_z( ref, shift ) * size_scale( ref.size(), n1, n2 );
}

double proportion_noncentrality( double p1, double p2, std::size_t n1, std::size_t n2 )
{
   const double v = p1 * ( 1 - p1 ) / static_cast< double >( std::max< std::size_t >( n1, 1 ) ) + p2 * ( 1 - p2 ) / static_cast< double >( std::max< std::size_t >( n2, 1 ) );
   return v > 0 ? ( p2 - p1 ) / std::sqrt( v ) : ( p1 == p2 ? 0.0 : infinity );
}

double minimum_detectable_factor( const std::vector< timed_run >& reference, std::size_t n1, std::size_t n2, double alpha, double power )
{
   const auto ref = thinned( reference, []( const timed_run& a, const timed_run& b ) { return a.time < b.time; } );
   if( ref.empty() ) {
      return infinity;
   }
   const double scale = size_scale( ref.size(), n1, n2 );
   const double log_factor = solve_increasing( [ & ]( double lf ) { return logrank_reference_z( ref, std::exp( lf ) ) * scale; }, 0.0, std::log( 100.0 ), target_z( alpha, power ) );
   return std::exp( log_factor );
}

double minimum_detectable_shift( const std::vector< double >& reference, double scale, std::size_t n1, std::size_t n2, double alpha, double power )
{
   const auto ref = sorted_reference( reference );
   const double unit = std::abs( scale );
   if( ref.empty() || !( unit > 0 ) ) {
      return infinity;
   }
   const double s = size_scale( ref.size(), n1, n2 );
   return solve_increasing( [ & ]( double r ) { return rank_reference_z( ref, r * unit ) * s; }, 0.0, 100.0, target_z( alpha, power ) );
}

double minimum_detectable_drop( double p, std::size_t n1, std::size_t n2, double alpha, double power )
{
   if( !( p > 0 ) ) {
      return infinity;
   }
   return solve_increasing( [ & ]( double d ) { return proportion_noncentrality( p, p - d, n1, n2 ); }, 0.0, p, target_z( alpha, power ) );
}

std::size_t runs_needed_time( const std::vector< timed_run >& reference, double factor, double alpha, double power )
{
   const auto ref = thinned( reference, []( const timed_run& a, const timed_run& b ) { return a.time < b.time; } );
   if( ref.empty() ) {
      return 0;
   }
   const double z = logrank_reference_z( ref, factor );
   const double t = target_z( alpha, power );
   return z == 0 ? 0 : ceil_runs( static_cast< double >( ref.size() ) * t * t / ( z * z ) );
}

std::size_t runs_needed_shift( const std::vector< double >& reference, double scale, double relative, double alpha, double power )
{
   const auto ref = sorted_reference( reference );
   if( ref.empty() ) {
      return 0;
   }
   const double z = rank_reference_z( ref, relative * std::abs( scale ) );
   const double t = target_z( alpha, power );
   return z == 0 ? 0 : ceil_runs( static_cast< double >( ref.size() ) * t * t / ( z * z ) );
}

std::size_t runs_needed_rate( double p, double relative, double alpha, double power )
{
   const double p2 = p * ( 1 - relative );
   const double d = p - p2;
   const double t = target_z( alpha, power );
   return d > 0 ? ceil_runs( t * t * ( p * ( 1 - p ) + p2 * ( 1 - p2 ) ) / ( d * d ) ) : 0;
}

}  // namespace benchlog::compare
