#include "benchlog/compare/ranks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "benchlog/compare/distributions.hpp"

namespace benchlog::compare {

namespace {

constexpr std::size_t exact_limit = 50;

bool has_ties( std::vector< double > all )
{
   std::sort( all.begin(), all.end() );
   return std::adjacent_find( all.begin(), all.end() ) != all.end();
}

bool use_exact( std::size_t m, std::size_t n, bool ties, rank_method method )
{
   switch( method ) {
      case rank_method::exact:
         return true;
      case rank_method::asymptotic:
         return false;
      case rank_method::automatic:
         break;
   }
   return !ties && m < exact_limit && n < exact_limit;
}

// Frequencies of U = 0..m n among the C(m + n, m) arrangements:
// f(i, j, u) = f(i - 1, j, u - j) + f(i, j - 1, u), built up over i.
std::vector< double > u_frequencies( std::size_t m, std::size_t n )
{
   const std::size_t top = m * n;
   // row[j] holds f(i, j, .) for the current i.
   std::vector< std::vector< double > > row( n + 1, std::vector< double >( top + 1, 0.0 ) );
   for( std::size_t j = 0; j <= n; ++j ) {
      row[ j ][ 0 ] = 1;  // i = 0: one arrangement, U = 0
   }
   for( std::size_t i = 1; i <= m; ++i ) {
      // f(i, 0, .) = delta at 0: row[0] unchanged.
      for( std::size_t j = 1; j <= n; ++j ) {
         std::vector< double > next( top + 1, 0.0 );
         const std::size_t limit = i * j;
         for( std::size_t u = 0; u <= limit; ++u ) {
            double v = row[ j - 1 ][ u ];  // f(i, j - 1, u): already updated to i
            if( u >= j ) {
               v += row[ j ][ u - j ];  // f(i - 1, j, u - j)
            }
            next[ u ] = v;
         }
         row[ j ].swap( next );
      }
   }
   return row[ n ];
}

std::vector< double > u_cumulative( std::size_t m, std::size_t n )
{
   std::vector< double > f = u_frequencies( m, n );
   double total = 0;
   for( double v : f ) {
      total += v;
   }
   double running = 0;
   for( double& v : f ) {
      running += v;
      v = running / total;
   }
   return f;
}

// Tie-corrected standard deviation of U under the null.
double u_sigma( const std::vector< double >& x, const std::vector< double >& y )
{
   std::vector< double > all( x );
   all.insert( all.end(), y.begin(), y.end() );
   std::sort( all.begin(), all.end() );
   return u_sigma_sorted( all, x.size(), y.size() );
}

// For each y_j, the first x_i with y_j - x_i <= d (x sorted ascending: the x_i with
// y_j - x_i > d are a prefix, and it grows with j). The differences are compared as
// computed, so counting and listing agree exactly, also with ties.
template< typename F >
void for_each_boundary( const std::vector< double >& x, const std::vector< double >& y, double d, F f )
{
   std::size_t i = 0;
   for( std::size_t j = 0; j < y.size(); ++j ) {
      while( i < x.size() && y[ j ] - x[ i ] > d ) {
         ++i;
      }
      f( j, i );
   }
}

// #(y_j - x_i <= d) for sorted samples.
double count_at_most( const std::vector< double >& x, const std::vector< double >& y, double d )
{
   double count = 0;
   for_each_boundary( x, y, d, [ & ]( std::size_t, std::size_t i ) { count += static_cast< double >( x.size() - i ); } );
   return count;
}

}  // namespace

double u_sigma_sorted( const std::vector< double >& all, std::size_t m_count, std::size_t n_count )
{
   double tie_sum = 0;
   for( std::size_t i = 0; i < all.size(); ) {
      std::size_t j = i;
      while( j < all.size() && all[ j ] == all[ i ] ) {
         ++j;
      }
      const double t = static_cast< double >( j - i );
      tie_sum += t * t * t - t;
      i = j;
   }
   const double m = static_cast< double >( m_count );
   const double n = static_cast< double >( n_count );
   const double big_n = m + n;
   return big_n > 1 ? std::sqrt( m * n / 12 * ( ( big_n + 1 ) - tie_sum / ( big_n * ( big_n - 1 ) ) ) ) : 0.0;
}

double mann_whitney_cdf( std::size_t m, std::size_t n, double u )
{
   if( u < 0 ) {
      return 0;
   }
   const std::vector< double > cdf = u_cumulative( m, n );
   const auto k = static_cast< std::size_t >( std::floor( u ) );
   return k >= cdf.size() ? 1.0 : cdf[ k ];
}

mann_whitney_result mann_whitney( const std::vector< double >& x, const std::vector< double >& y, rank_method method )
{
   mann_whitney_result r;
   r.n_x = x.size();
   r.n_y = y.size();
   if( x.empty() || y.empty() ) {
      return r;
   }
   std::vector< double > xs( x );
   std::vector< double > ys( y );
   std::sort( xs.begin(), xs.end() );
   std::sort( ys.begin(), ys.end() );
   // U of y = sum over y_j of #(x < y_j) + #(x == y_j) / 2.
   double u = 0;
   for( double v : ys ) {
      const auto lo = std::lower_bound( xs.begin(), xs.end(), v );
      const auto hi = std::upper_bound( lo, xs.end(), v );
      u += static_cast< double >( lo - xs.begin() ) + static_cast< double >( hi - lo ) / 2;
   }
   r.u = u;
   const double m = static_cast< double >( x.size() );
   const double n = static_cast< double >( y.size() );
   std::vector< double > all( x );
   all.insert( all.end(), y.begin(), y.end() );
   r.exact = use_exact( x.size(), y.size(), has_ties( all ), method );
   const double u_big = std::max( u, m * n - u );
   if( r.exact ) {
      // 2 P(U >= u_big), summed over the upper tail itself (1 - cdf would cancel).
      const std::vector< double > f = u_frequencies( x.size(), y.size() );
      double total = 0;
      double upper = 0;
      const auto k = static_cast< std::size_t >( std::ceil( u_big ) );
      for( std::size_t i = 0; i < f.size(); ++i ) {
         total += f[ i ];
         upper += i >= k ? f[ i ] : 0.0;
      }
      r.p = std::min( 1.0, 2 * upper / total );
   }
   else {
      const double sigma = u_sigma( x, y );
      if( sigma > 0 ) {
         const double z = ( u_big - m * n / 2 - 0.5 ) / sigma;
         r.p = std::min( 1.0, 2 * normal_sf( z ) );
      }
   }
   return r;
}

double kth_difference( const std::vector< double >& x, const std::vector< double >& y, double k )
{
   // Bisection on the value until few differences remain between the bounds, then
   // list those and select: never stores the m n differences.
   double lo = y.front() - x.back();   // count_at_most(lo) >= 1
   double hi = y.back() - x.front();   // count = m n
   if( k <= 1 ) {
      return lo;
   }
   const double total = static_cast< double >( x.size() ) * static_cast< double >( y.size() );
   if( k >= total ) {
      return hi;
   }
   // Invariant: count(lo') < k <= count(hi) with lo' just below lo.
   double below = lo - ( std::abs( lo ) + 1 );  // count(below) = 0
   const double window = static_cast< double >( x.size() + y.size() );
   double c_below = 0;
   double c_hi = total;
   for( int iteration = 0; iteration < 200 && c_hi - c_below > window; ++iteration ) {
      const double mid = below + ( hi - below ) / 2;
      if( mid <= below || mid >= hi ) {
         break;
      }
      const double c_mid = count_at_most( x, y, mid );
      if( c_mid >= k ) {
         hi = mid;
         c_hi = c_mid;
      }
      else {
         below = mid;
         c_below = c_mid;
      }
   }
   // The differences in (below, hi], sorted; the answer is among them.
   std::vector< std::size_t > first_at_most_hi( y.size() );
   for_each_boundary( x, y, hi, [ & ]( std::size_t j, std::size_t i ) { first_at_most_hi[ j ] = i; } );
   std::vector< double > between;
   for_each_boundary( x, y, below, [ & ]( std::size_t j, std::size_t first_at_most_below ) {
      for( std::size_t i = first_at_most_hi[ j ]; i < first_at_most_below; ++i ) {
         between.push_back( y[ j ] - x[ i ] );
      }
   } );
   std::sort( between.begin(), between.end() );
   const auto index = static_cast< std::ptrdiff_t >( k - c_below ) - 1;
   if( index < 0 || between.empty() ) {
      return hi;
   }
   return between[ static_cast< std::size_t >( std::min< std::ptrdiff_t >( index, static_cast< std::ptrdiff_t >( between.size() ) - 1 ) ) ];
}

shift_estimate hodges_lehmann( std::vector< double > x, std::vector< double > y, double confidence, rank_method method )
{
   shift_estimate out;
   if( x.empty() || y.empty() ) {
      out.estimate = out.ci.low = out.ci.high = std::numeric_limits< double >::quiet_NaN();
      return out;
   }
   std::vector< double > all( x );
   all.insert( all.end(), y.begin(), y.end() );
   const bool exact = use_exact( x.size(), y.size(), has_ties( all ), method );
   const double sigma = u_sigma( x, y );
   std::sort( x.begin(), x.end() );
   std::sort( y.begin(), y.end() );
   const double mn = static_cast< double >( x.size() ) * static_cast< double >( y.size() );
   const double half = std::floor( mn / 2 );
   out.estimate = std::fmod( mn, 2.0 ) == 1 ? kth_difference( x, y, half + 1 ) : ( kth_difference( x, y, half ) + kth_difference( x, y, half + 1 ) ) / 2;
   const double alpha = 1 - confidence;
   // c: the rank of the lower end among the sorted differences; the upper end is mn + 1 - c.
   double c = 1;
   if( exact ) {
      // R: qu = qwilcox(alpha / 2, m, n), the smallest u with P(U <= u) >= alpha / 2; 0 -> 1.
      const std::vector< double > cdf = u_cumulative( x.size(), y.size() );
      std::size_t qu = 0;
      while( qu < cdf.size() && cdf[ qu ] < alpha / 2 * ( 1 - 1e-12 ) ) {
         ++qu;
      }
      c = qu == 0 ? 1 : static_cast< double >( qu );
   }
   else {
      c = std::max( 1.0, std::floor( mn / 2 - two_sided_z( alpha ) * sigma ) );
   }
   out.ci.low = kth_difference( x, y, c );
   out.ci.high = kth_difference( x, y, mn + 1 - c );
   return out;
}

double cliffs_delta( const mann_whitney_result& r )
{
   const double mn = static_cast< double >( r.n_x ) * static_cast< double >( r.n_y );
   return mn > 0 ? 2 * r.u / mn - 1 : 0.0;
}

const char* cliffs_delta_magnitude( double delta )
{
   const double a = std::abs( delta );
   return a < 0.147 ? "negligible" : a < 0.33 ? "small" : a < 0.474 ? "medium" : "large";
}

}  // namespace benchlog::compare
