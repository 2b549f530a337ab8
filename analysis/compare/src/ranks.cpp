#include "benchlog/compare/ranks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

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
   // Selection in the implicit m x n matrix of the differences d(i, j) = y_j - x_i
   // (Monahan 1984; Johnson & Mizoguchi 1978): each row j is decreasing in i, so the
   // differences strictly between two values are one interval [lo_j, hi_j) of each
   // row. A random active difference is the pivot; two-pointer counts of the active
   // ones below and equal to it keep one side, or return it when the k-th is one of
   // the equal ones (ties never need listing). Expected O(log(m n)) rounds of
   // O(m + n); memory O(m + n). The differences are compared as computed, and the
   // rounding of y_j - x_i is monotone in both, so the rows stay sorted.
   const std::size_t m = x.size();
   const std::size_t n = y.size();
   const double total = static_cast< double >( m ) * static_cast< double >( n );
   if( k <= 1 ) {
      k = 1;
   }
   if( k >= total ) {
      k = total;
   }
   std::vector< std::size_t > lo( n, 0 );
   std::vector< std::size_t > hi( n, m );
   std::vector< std::size_t > below( n );
   std::vector< std::size_t > at_most( n );
   // Rank among the active differences, 1-based; the active ones are the candidates.
   auto rank = static_cast< std::uint64_t >( k );
   std::uint64_t active = static_cast< std::uint64_t >( m ) * n;
   std::mt19937_64 rng( 0x5eedu );
   const auto d = [ & ]( std::size_t i, std::size_t j ) { return y[ j ] - x[ i ]; };
   while( active > 2 * ( m + n ) ) {
      // A uniformly random active difference.
      std::uint64_t pick = std::uniform_int_distribution< std::uint64_t >( 0, active - 1 )( rng );
      std::size_t row = 0;
      while( pick >= hi[ row ] - lo[ row ] ) {
         pick -= hi[ row ] - lo[ row ];
         ++row;
      }
      const double pivot = d( lo[ row ] + static_cast< std::size_t >( pick ), row );
      // Per row, the first i with d < pivot and with d <= pivot: non-decreasing in j.
      std::uint64_t less = 0;
      std::uint64_t less_equal = 0;
      std::size_t a = 0;
      std::size_t b = 0;
      for( std::size_t j = 0; j < n; ++j ) {
         while( a < m && d( a, j ) >= pivot ) {
            ++a;
         }
         while( b < m && d( b, j ) > pivot ) {
            ++b;
         }
         below[ j ] = std::clamp( a, lo[ j ], hi[ j ] );
         at_most[ j ] = std::clamp( b, lo[ j ], hi[ j ] );
         less += hi[ j ] - below[ j ];
         less_equal += hi[ j ] - at_most[ j ];
      }
      if( rank <= less ) {
         lo.swap( below );   // keep d < pivot: the end of each row
         active = less;
      }
      else if( rank <= less_equal ) {
         return pivot;
      }
      else {
         hi.swap( at_most );   // keep d > pivot: the start of each row
         rank -= less_equal;
         active -= less_equal;
      }
   }
   std::vector< double > rest;
   rest.reserve( static_cast< std::size_t >( active ) );
   for( std::size_t j = 0; j < n; ++j ) {
      for( std::size_t i = lo[ j ]; i < hi[ j ]; ++i ) {
         rest.push_back( d( i, j ) );
      }
   }
   if( rest.empty() ) {
      return std::numeric_limits< double >::quiet_NaN();
   }
   const auto at = rest.begin() + static_cast< std::ptrdiff_t >( std::min< std::uint64_t >( rank, rest.size() ) - 1 );
   std::nth_element( rest.begin(), at, rest.end() );
   return *at;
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
