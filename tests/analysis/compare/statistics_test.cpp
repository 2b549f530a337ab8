// Every statistic of benchlog compare against an independent implementation, on
// many generated inputs: scipy (Mann-Whitney U exact and asymptotic, Fisher's exact
// test) and R (survival::survfit medians and intervals, survival::survdiff,
// wilcox.test's Hodges-Lehmann interval, prop.test's Wilson interval, p.adjust).
// One interpreter process per reference, over all cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "benchlog/compare/adjust.hpp"
#include "benchlog/compare/distributions.hpp"
#include "benchlog/compare/proportions.hpp"
#include "benchlog/compare/ranks.hpp"
#include "benchlog/compare/survival.hpp"
#include "support.hpp"

namespace bc = benchlog::compare;
namespace fs = std::filesystem;
using namespace benchlog::test;

namespace {

const fs::path test_dir = BENCHLOG_COMPARE_TEST_DIR;

bool close( double a, double b, double relative, double absolute = 1e-12 )
{
   if( std::isnan( a ) || std::isnan( b ) ) {
      return std::isnan( a ) && std::isnan( b );
   }
   return std::abs( a - b ) <= absolute + relative * std::max( std::abs( a ), std::abs( b ) );
}

std::vector< double > continuous( std::mt19937_64& rng, std::size_t n, double shift )
{
   std::lognormal_distribution< double > d( shift, 0.7 );
   std::vector< double > v;
   for( std::size_t i = 0; i < n; ++i ) {
      v.push_back( d( rng ) );
   }
   return v;
}

std::vector< double > with_ties( std::mt19937_64& rng, std::size_t n, double shift )
{
   std::vector< double > v = continuous( rng, n, shift );
   for( double& x : v ) {
      x = std::round( x * 4 ) / 4;
   }
   return v;
}

// Censored times: lognormal, censored at a limit or at random (unsolved runs).
std::vector< bc::observation > censored( std::mt19937_64& rng, std::size_t n, double shift, double limit, double failure, bool round )
{
   std::lognormal_distribution< double > d( shift, 0.8 );
   std::bernoulli_distribution fails( failure );
   std::vector< bc::observation > v;
   for( std::size_t i = 0; i < n; ++i ) {
      double t = d( rng );
      if( round ) {
         t = std::round( t * 10 ) / 10 + 0.1;
      }
      if( t > limit || fails( rng ) ) {
         v.push_back( { limit, false } );
      }
      else {
         v.push_back( { t, true } );
      }
   }
   return v;
}

std::pair< std::string, std::string > columns( const std::vector< bc::observation >& v )
{
   std::vector< double > t;
   std::vector< double > e;
   for( const auto& o : v ) {
      t.push_back( o.time );
      e.push_back( o.event ? 1 : 0 );
   }
   return { numbers( t ), numbers( e ) };
}

}  // namespace

TEST( compare_statistics, normal_distribution_and_chi_square )
{
   EXPECT_NEAR( bc::two_sided_z( 0.05 ), 1.959963984540054, 1e-13 );
   EXPECT_NEAR( bc::normal_quantile( 0.8 ), 0.8416212335729143, 1e-13 );
   EXPECT_NEAR( bc::normal_quantile( 1e-10 ), -6.361340902404056, 1e-10 );
   EXPECT_NEAR( bc::chi_square_1_sf( 3.841458820694124 ), 0.05, 1e-13 );
   for( double p = 0.001; p < 1; p += 0.01 ) {
      EXPECT_NEAR( bc::normal_cdf( bc::normal_quantile( p ) ), p, 1e-14 );
   }
}

TEST( compare_statistics, newcombe_published_examples )
{
   // Newcombe (1998), Statistics in Medicine 17:873-890, Table II, method 10.
   auto d = bc::newcombe_difference( 48, 80, 56, 70 );  // 56/70 - 48/80
   EXPECT_NEAR( d.difference, 0.2, 1e-12 );
   EXPECT_NEAR( d.ci.low, 0.0524, 5e-5 );
   EXPECT_NEAR( d.ci.high, 0.3339, 5e-5 );
   d = bc::newcombe_difference( 0, 29, 5, 56 );  // 5/56 - 0/29
   EXPECT_NEAR( d.ci.low, -0.0381, 5e-5 );
   EXPECT_NEAR( d.ci.high, 0.1926, 5e-5 );
   d = bc::newcombe_difference( 0, 20, 0, 10 );  // 0/10 - 0/20
   EXPECT_NEAR( d.ci.low, -0.1611, 5e-5 );
   EXPECT_NEAR( d.ci.high, 0.2775, 5e-5 );
}

TEST( compare_statistics, scipy_agrees )
{
   if( run_shell( "/usr/bin/python3 -c 'import scipy' 2>/dev/null" ).status != 0 ) {
      GTEST_SKIP() << "python3-scipy is not installed";
   }
   temp_dir dir;
   std::mt19937_64 rng( 20261217 );
   std::ofstream cases( dir / "cases.jsonl" );
   struct mwu_case {
      std::vector< double > x, y;
      bc::rank_method method;
   };
   std::map< int, mwu_case > mwu;
   std::map< int, std::array< std::uint64_t, 4 > > fisher;
   int id = 0;
   std::uniform_int_distribution< std::size_t > small( 2, 30 );
   std::uniform_int_distribution< std::size_t > large( 8, 300 );
   std::uniform_real_distribution< double > shift( -0.8, 0.8 );
   for( int i = 0; i < 300; ++i, ++id ) {
      mwu_case c{ continuous( rng, small( rng ), 0 ), continuous( rng, small( rng ), shift( rng ) ), bc::rank_method::exact };
      cases << "{\"id\": " << id << ", \"kind\": \"mwu\", \"method\": \"exact\", \"x\": [" << numbers( c.x ) << "], \"y\": [" << numbers( c.y ) << "]}\n";
      mwu[ id ] = c;
   }
   for( int i = 0; i < 300; ++i, ++id ) {
      mwu_case c{ with_ties( rng, large( rng ), 0 ), with_ties( rng, large( rng ), shift( rng ) / 3 ), bc::rank_method::asymptotic };
      cases << "{\"id\": " << id << ", \"kind\": \"mwu\", \"method\": \"asymptotic\", \"x\": [" << numbers( c.x ) << "], \"y\": [" << numbers( c.y ) << "]}\n";
      mwu[ id ] = c;
   }
   std::uniform_int_distribution< std::uint64_t > runs( 1, 300 );
   std::uniform_real_distribution< double > rate( 0, 1 );
   for( int i = 0; i < 400; ++i, ++id ) {
      const std::uint64_t n1 = runs( rng ) / ( i % 3 == 0 ? 20 : 1 ) + 1;
      const std::uint64_t n2 = runs( rng ) / ( i % 3 == 0 ? 20 : 1 ) + 1;
      const double p = rate( rng );
      const double q = i % 2 == 0 ? p : rate( rng );
      std::binomial_distribution< std::uint64_t > b1( n1, p );
      std::binomial_distribution< std::uint64_t > b2( n2, q );
      const std::uint64_t x1 = b1( rng );
      const std::uint64_t x2 = b2( rng );
      fisher[ id ] = { x1, n1 - x1, x2, n2 - x2 };
      cases << "{\"id\": " << id << ", \"kind\": \"fisher\", \"table\": [[" << x1 << ", " << n1 - x1 << "], [" << x2 << ", " << n2 - x2 << "]]}\n";
   }
   cases.close();
   ASSERT_EQ( run_shell( "/usr/bin/python3 " + shell_quote( test_dir / "scipy_reference.py" ) + ' ' + shell_quote( dir / "cases.jsonl" ) + ' ' + shell_quote( dir / "out.txt" ) ).status, 0 );
   const auto expected = read_results( dir / "out.txt" );
   ASSERT_EQ( expected.size(), mwu.size() + fisher.size() );
   std::size_t exact_cases = 0;
   for( const auto& [ i, c ] : mwu ) {
      const auto r = bc::mann_whitney( c.x, c.y, c.method );
      exact_cases += r.exact ? 1 : 0;
      EXPECT_DOUBLE_EQ( r.u, expected.at( i )[ 0 ] ) << "case " << i;
      EXPECT_TRUE( close( r.p, expected.at( i )[ 1 ], 1e-9 ) ) << "case " << i << ": " << r.p << " vs scipy " << expected.at( i )[ 1 ];
      if( c.method == bc::rank_method::asymptotic ) {
         EXPECT_DOUBLE_EQ( r.u, bc::mann_whitney( c.x, c.y ).u );
      }
   }
   EXPECT_EQ( exact_cases, 300u );
   for( const auto& [ i, t ] : fisher ) {
      const double p = bc::fisher_exact( t[ 0 ], t[ 1 ], t[ 2 ], t[ 3 ] );
      EXPECT_TRUE( close( p, expected.at( i )[ 0 ], 1e-8 ) ) << "case " << i << " [[" << t[ 0 ] << ", " << t[ 1 ] << "], [" << t[ 2 ] << ", " << t[ 3 ] << "]]: " << p << " vs scipy " << expected.at( i )[ 0 ];
   }
}

TEST( compare_statistics, r_agrees )
{
   if( run_shell( "Rscript -e 'library(survival)' >/dev/null 2>&1" ).status != 0 ) {
      GTEST_SKIP() << "R with the survival package is not installed";
   }
   temp_dir dir;
   std::mt19937_64 rng( 17122026 );
   std::ofstream cases( dir / "cases.txt" );
   std::map< int, std::vector< bc::observation > > km;
   std::map< int, std::pair< std::vector< bc::observation >, std::vector< bc::observation > > > lr;
   std::map< int, std::pair< std::vector< double >, std::vector< double > > > wilcox;
   std::map< int, std::pair< std::vector< double >, bc::correction > > adjust;
   std::map< int, std::array< std::uint64_t, 2 > > wilson;
   std::uniform_int_distribution< std::size_t > size( 3, 150 );
   std::uniform_real_distribution< double > shift( -0.7, 0.7 );
   std::uniform_real_distribution< double > failure( 0, 0.6 );
   std::uniform_real_distribution< double > limit( 0.8, 6 );
   int id = 0;
   for( int i = 0; i < 400; ++i, ++id ) {
      // Rounded times give ties, and flat stretches at exactly 0.5 (the midpoint rule).
      km[ id ] = censored( rng, i % 7 == 0 ? 2 * ( size( rng ) / 2 ) : size( rng ), shift( rng ), limit( rng ), failure( rng ), i % 2 == 0 );
      const auto [ t, e ] = columns( km[ id ] );
      cases << id << "\tkm\t" << t << '\t' << e << '\n';
   }
   for( int i = 0; i < 400; ++i, ++id ) {
      const double l = limit( rng );
      const double f = failure( rng );
      lr[ id ] = { censored( rng, size( rng ), 0, l, f, i % 2 == 0 ), censored( rng, size( rng ), i % 3 == 0 ? 0 : shift( rng ), l, f, i % 2 == 0 ) };
      const auto [ t1, e1 ] = columns( lr[ id ].first );
      const auto [ t2, e2 ] = columns( lr[ id ].second );
      cases << id << "\tlogrank\t" << t1 << '\t' << e1 << '\t' << t2 << '\t' << e2 << '\n';
   }
   std::uniform_int_distribution< std::size_t > small( 3, 45 );
   for( int i = 0; i < 250; ++i, ++id ) {
      wilcox[ id ] = { continuous( rng, small( rng ), 0 ), continuous( rng, small( rng ), shift( rng ) ) };
      cases << id << "\twilcox\t" << numbers( wilcox[ id ].first ) << '\t' << numbers( wilcox[ id ].second ) << '\n';
   }
   std::uniform_real_distribution< double > unit( 0, 1 );
   for( int i = 0; i < 100; ++i, ++id ) {
      std::vector< double > p;
      const std::size_t n = small( rng );
      for( std::size_t k = 0; k < n; ++k ) {
         p.push_back( k % 4 == 0 ? unit( rng ) * 1e-3 : unit( rng ) );
      }
      adjust[ id ] = { p, i % 2 == 0 ? bc::correction::holm : bc::correction::bh };
      cases << id << '\t' << ( i % 2 == 0 ? "holm" : "BH" ) << '\t' << numbers( p ) << '\n';
   }
   std::uniform_int_distribution< std::uint64_t > trials( 1, 400 );
   for( int i = 0; i < 100; ++i, ++id ) {
      const std::uint64_t n = trials( rng );
      std::binomial_distribution< std::uint64_t > b( n, i % 10 == 0 ? 0.0 : unit( rng ) );
      wilson[ id ] = { b( rng ), n };
      cases << id << "\twilson\t" << wilson[ id ][ 0 ] << '\t' << n << '\n';
   }
   cases.close();
   ASSERT_EQ( run_shell( "Rscript " + shell_quote( test_dir / "r_reference.R" ) + ' ' + shell_quote( dir / "cases.txt" ) + ' ' + shell_quote( dir / "out.txt" ) ).status, 0 );
   const auto expected = read_results( dir / "out.txt" );
   ASSERT_EQ( expected.size(), static_cast< std::size_t >( id ) );
   std::size_t defined_intervals = 0;
   for( const auto& [ i, sample ] : km ) {
      const auto m = bc::km_median( bc::kaplan_meier( sample ) );
      const auto& e = expected.at( i );
      EXPECT_TRUE( close( m.median, e[ 0 ], 1e-12 ) ) << "case " << i << " median " << m.median << " vs R " << e[ 0 ] << "\n" << columns( sample ).first << "\n" << columns( sample ).second;
      EXPECT_TRUE( close( m.low, e[ 1 ], 1e-12 ) ) << "case " << i << " lower " << m.low << " vs R " << e[ 1 ];
      EXPECT_TRUE( close( m.high, e[ 2 ], 1e-12 ) ) << "case " << i << " upper " << m.high << " vs R " << e[ 2 ];
      defined_intervals += std::isnan( m.high ) ? 0 : 1;
   }
   EXPECT_GT( defined_intervals, 100u );   // the cases are not all degenerate
   for( const auto& [ i, samples ] : lr ) {
      const auto r = bc::logrank( samples.first, samples.second );
      EXPECT_TRUE( close( r.chi_square, expected.at( i )[ 0 ], 1e-9 ) ) << "case " << i << " chisq " << r.chi_square << " vs R " << expected.at( i )[ 0 ];
      EXPECT_TRUE( close( r.p, expected.at( i )[ 1 ], 1e-8 ) ) << "case " << i << " p " << r.p << " vs R " << expected.at( i )[ 1 ];
   }
   for( const auto& [ i, samples ] : wilcox ) {
      const auto hl = bc::hodges_lehmann( samples.first, samples.second );
      const auto mw = bc::mann_whitney( samples.first, samples.second );
      const auto& e = expected.at( i );
      EXPECT_TRUE( close( hl.estimate, e[ 0 ], 1e-12 ) ) << "case " << i << " estimate " << hl.estimate << " vs R " << e[ 0 ];
      EXPECT_TRUE( close( hl.ci.low, e[ 1 ], 1e-12 ) ) << "case " << i << " lower " << hl.ci.low << " vs R " << e[ 1 ];
      EXPECT_TRUE( close( hl.ci.high, e[ 2 ], 1e-12 ) ) << "case " << i << " upper " << hl.ci.high << " vs R " << e[ 2 ];
      EXPECT_TRUE( close( mw.p, e[ 3 ], 1e-9 ) ) << "case " << i << " p " << mw.p << " vs R " << e[ 3 ];
   }
   for( const auto& [ i, c ] : adjust ) {
      const auto got = bc::adjust_p_values( c.first, c.second );
      ASSERT_EQ( got.size(), expected.at( i ).size() );
      for( std::size_t k = 0; k < got.size(); ++k ) {
         EXPECT_TRUE( close( got[ k ], expected.at( i )[ k ], 1e-12 ) ) << "case " << i << " p " << k;
      }
   }
   for( const auto& [ i, c ] : wilson ) {
      const auto w = bc::wilson_interval( c[ 0 ], c[ 1 ] );
      EXPECT_TRUE( close( w.low, expected.at( i )[ 0 ], 1e-9 ) ) << "case " << i << ": " << c[ 0 ] << "/" << c[ 1 ];
      EXPECT_TRUE( close( w.high, expected.at( i )[ 1 ], 1e-9 ) ) << "case " << i << ": " << c[ 0 ] << "/" << c[ 1 ];
   }
}

TEST( compare_statistics, hodges_lehmann_selection_matches_all_differences )
{
   // The k-th difference is found without listing the m n differences; check it
   // against the sorted list, with ties and the normal-approximation interval.
   std::mt19937_64 rng( 7 );
   std::uniform_int_distribution< std::size_t > size( 1, 400 );
   // Every third case has only a few distinct values (integer attributes: segments,
   // states), where most differences are tied.
   std::uniform_int_distribution< int > few( 0, 3 );
   const auto integers = [ & ]( std::size_t n, int offset ) {
      std::vector< double > v;
      for( std::size_t k = 0; k < n; ++k ) {
         v.push_back( few( rng ) + offset );
      }
      return v;
   };
   for( int i = 0; i < 300; ++i ) {
      auto x = i % 3 == 2 ? integers( size( rng ), 0 ) : i % 3 ? with_ties( rng, size( rng ), 0 ) : continuous( rng, size( rng ), 0 );
      auto y = i % 3 == 2 ? integers( size( rng ), i % 2 ) : i % 3 ? with_ties( rng, size( rng ), 0.3 ) : continuous( rng, size( rng ), 0.2 );
      std::vector< double > d;
      for( double b : y ) {
         for( double a : x ) {
            d.push_back( b - a );
         }
      }
      std::sort( d.begin(), d.end() );
      std::sort( x.begin(), x.end() );
      std::sort( y.begin(), y.end() );
      for( double k : { 1.0, 2.0, double( d.size() / 3 + 1 ), double( d.size() / 2 + 1 ), double( d.size() ) } ) {
         EXPECT_EQ( bc::kth_difference( x, y, k ), d[ static_cast< std::size_t >( k ) - 1 ] ) << "case " << i << " k " << k;
      }
      const auto hl = bc::hodges_lehmann( x, y, 0.95, bc::rank_method::asymptotic );
      const double median = d.size() % 2 ? d[ d.size() / 2 ] : ( d[ d.size() / 2 - 1 ] + d[ d.size() / 2 ] ) / 2;
      EXPECT_DOUBLE_EQ( hl.estimate, median );
      // The interval's ends: the c-th and (mn + 1 - c)-th of the sorted differences.
      std::vector< double > pooled( x );
      pooled.insert( pooled.end(), y.begin(), y.end() );
      std::sort( pooled.begin(), pooled.end() );
      const double mn = static_cast< double >( d.size() );
      const auto c = static_cast< std::size_t >( std::max( 1.0, std::floor( mn / 2 - bc::two_sided_z( 0.05 ) * bc::u_sigma_sorted( pooled, x.size(), y.size() ) ) ) );
      EXPECT_EQ( hl.ci.low, d[ c - 1 ] ) << "case " << i;
      EXPECT_EQ( hl.ci.high, d[ d.size() - c ] ) << "case " << i;
   }
}
