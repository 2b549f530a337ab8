// The comparison: reading both sides, matching experiments and planners, one row
// per attribute, the correction over the family and the verdicts.
#include "benchlog/compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "benchlog/compare/distributions.hpp"
#include "benchlog/compare/power.hpp"
#include "benchlog/compare/ranks.hpp"
#include "benchlog/report.hpp"
#include "database.hpp"

namespace benchlog::compare {

namespace {

using report::detail::attribute_kind;
using report::detail::database;

constexpr double nan = std::numeric_limits< double >::quiet_NaN();
constexpr double infinity = std::numeric_limits< double >::infinity();
const double changes_needed[] = { 0.10, 0.25, 0.50 };

struct side_runs {
   const database* db = nullptr;
   std::vector< std::size_t > runs;   // run indices
   std::set< std::string > settings;
};

using group_key = std::pair< std::string, std::string >;   // experiment, planner ("" when pairing two planners)

std::unique_ptr< database > open( const std::string& path )
{
   try {
      return std::make_unique< database >( path );
   }
   catch( const report::report_error& e ) {
      throw compare_error( e.error_kind() == report::report_error::kind::io ? compare_error::kind::io : compare_error::kind::invalid, e.what() );
   }
}

std::vector< bool > selected_experiments( const database& db, const selection& s, const options& o )
{
   std::vector< int > columns;
   for( const auto& [ column, value ] : s.where ) {
      const auto it = std::find( db.experiment_columns.begin(), db.experiment_columns.end(), column );
      if( it == db.experiment_columns.end() ) {
         std::string known;
         for( const auto& c : db.experiment_columns ) {
            known += ( known.empty() ? "" : ", " ) + c;
         }
         throw compare_error( compare_error::kind::usage, db.path + ": no experiments column '" + column + "' (columns: " + known + ")" );
      }
      columns.push_back( static_cast< int >( it - db.experiment_columns.begin() ) );
   }
   std::vector< bool > keep( db.experiments.size(), false );
   for( std::size_t e = 0; e < db.experiments.size(); ++e ) {
      const auto& ex = db.experiments[ e ];
      bool ok = o.experiments.empty() || std::find( o.experiments.begin(), o.experiments.end(), ex.name ) != o.experiments.end();
      for( std::size_t c = 0; ok && c < columns.size(); ++c ) {
         const auto& cell = ex.cells[ static_cast< std::size_t >( columns[ c ] ) ];
         ok = cell && *cell == s.where[ c ].second;
      }
      keep[ e ] = ok;
   }
   return keep;
}

std::map< group_key, side_runs > collect( const database& db, const selection& s, const options& o, const std::string& only_planner )
{
   const std::vector< bool > keep = selected_experiments( db, s, o );
   std::map< group_key, side_runs > out;
   for( std::size_t r = 0; r < db.run_ids.size(); ++r ) {
      const std::size_t e = db.run_experiment[ r ];
      const auto& planner = db.planners[ db.run_planner[ r ] ];
      if( !keep[ e ] ) {
         continue;
      }
      if( !only_planner.empty() ? planner.label != only_planner : ( !s.planners.empty() && std::find( s.planners.begin(), s.planners.end(), planner.label ) == s.planners.end() ) ) {
         continue;
      }
      auto& side = out[ { db.experiments[ e ].name, only_planner.empty() ? planner.label : std::string() } ];
      side.db = &db;
      side.runs.push_back( r );
      side.settings.insert( planner.settings.begin(), planner.settings.end() );
   }
   return out;
}

// "range = 0.1\n;goal_bias = 0.05\n;" -> {range: 0.1, goal_bias: 0.05}
std::map< std::string, std::string > parse_settings( const std::set< std::string >& texts )
{
   std::map< std::string, std::string > out;
   for( const auto& text : texts ) {
      std::size_t start = 0;
      while( start < text.size() ) {
         std::size_t end = text.find( '\n', start );
         if( end == std::string::npos ) {
            end = text.size();
         }
         std::string line = text.substr( start, end - start );
         if( !line.empty() && line.front() == ';' ) {
            line.erase( 0, 1 );
         }
         const std::size_t eq = line.find( " = " );
         if( eq != std::string::npos ) {
            auto& v = out[ line.substr( 0, eq ) ];
            const std::string value = line.substr( eq + 3 );
            v = v.empty() || v == value ? value : v + "|" + value;
         }
         start = end + 1;
      }
   }
   return out;
}

std::string settings_difference( const side_runs& b, const side_runs& c )
{
   const auto sb = parse_settings( b.settings );
   const auto sc = parse_settings( c.settings );
   std::string out;
   std::set< std::string > keys;
   for( const auto& [ k, v ] : sb ) {
      keys.insert( k );
   }
   for( const auto& [ k, v ] : sc ) {
      keys.insert( k );
   }
   for( const auto& k : keys ) {
      const auto ib = sb.find( k );
      const auto ic = sc.find( k );
      const std::string vb = ib == sb.end() ? "(unset)" : ib->second;
      const std::string vc = ic == sc.end() ? "(unset)" : ic->second;
      if( vb != vc ) {
         out += ( out.empty() ? "" : ", " ) + k + " " + vb + " -> " + vc;
      }
   }
   return out;
}

double value_of( const side_runs& s, std::size_t attribute, std::size_t run )
{
   return s.db->attributes[ attribute ].values[ run ];
}

std::optional< std::size_t > attribute_index( const database& db, const std::string& column )
{
   for( std::size_t a = 0; a < db.attributes.size(); ++a ) {
      if( db.attributes[ a ].column == column ) {
         return a;
      }
   }
   return std::nullopt;
}

// Time to solve of each run: censored at the experiment's time limit when unsolved.
std::vector< timed_run > timed_runs( const side_runs& s )
{
   std::vector< timed_run > out;
   const database& db = *s.db;
   if( !db.time_attribute ) {
      return out;
   }
   for( std::size_t r : s.runs ) {
      const double limit = db.experiments[ db.run_experiment[ r ] ].time_limit;
      const double t = value_of( s, *db.time_attribute, r );
      const bool solved = db.solved_attribute ? value_of( s, *db.solved_attribute, r ) == 1 : !std::isnan( t );
      if( solved ) {
         if( std::isnan( t ) ) {
            continue;
         }
         out.push_back( { t, true, std::isfinite( limit ) ? std::max( limit, t ) : t } );
      }
      else {
         const double at = std::isfinite( limit ) && limit > 0 ? limit : t;
         if( std::isnan( at ) ) {
            continue;
         }
         out.push_back( { at, false, at } );
      }
   }
   return out;
}

std::vector< observation > observations( const std::vector< timed_run >& runs )
{
   std::vector< observation > out;
   out.reserve( runs.size() );
   for( const auto& r : runs ) {
      out.push_back( { r.time, r.solved } );
   }
   return out;
}

double median_of( std::vector< double > v )
{
   if( v.empty() ) {
      return nan;
   }
   const std::size_t h = v.size() / 2;
   std::nth_element( v.begin(), v.begin() + static_cast< std::ptrdiff_t >( h ), v.end() );
   const double upper = v[ h ];
   if( v.size() % 2 == 1 ) {
      return upper;
   }
   return ( *std::max_element( v.begin(), v.begin() + static_cast< std::ptrdiff_t >( h ) ) + upper ) / 2;
}

direction better_for( const std::string& name, const options& o )
{
   const auto d = o.directions.find( name );
   return d != o.directions.end() ? d->second : known_direction( name );
}

attribute_comparison compare_rate( const std::string& name, const std::vector< double >& b, const std::vector< double >& c, const options& o )
{
   attribute_comparison a;
   a.attribute = name;
   a.better = better_for( name, o );
   a.kind = test_kind::rate;
   a.test = "Fisher exact";
   const auto count = []( const std::vector< double >& v ) {
      std::uint64_t t = 0;
      for( double x : v ) {
         t += x == 1 ? 1 : 0;
      }
      return t;
   };
   const std::uint64_t xb = count( b );
   const std::uint64_t xc = count( c );
   a.n_baseline = b.size();
   a.n_candidate = c.size();
   const double confidence = 1 - o.alpha;
   a.baseline = b.empty() ? nan : static_cast< double >( xb ) / static_cast< double >( b.size() );
   a.candidate = c.empty() ? nan : static_cast< double >( xc ) / static_cast< double >( c.size() );
   a.baseline_ci = wilson_interval( xb, b.size(), confidence );
   a.candidate_ci = wilson_interval( xc, c.size(), confidence );
   const auto d = newcombe_difference( xb, b.size(), xc, c.size(), confidence );
   a.change = d.difference;
   a.change_ci = d.ci;
   a.shift = nan;
   a.shift_ci = { nan, nan };
   a.cliffs_delta = nan;
   a.p = fisher_exact( xb, b.size() - xb, xc, c.size() - xc );
   // The bad direction: a drop of a rate where higher is better, else a rise (a drop of 1 - p).
   const double rate = std::isnan( a.baseline ) ? 0 : a.baseline;
   const double p = a.better == direction::lower_is_better || ( a.better == direction::none && rate < 0.5 ) ? 1 - rate : rate;
   a.minimum_detectable = minimum_detectable_drop( p, b.size(), c.size(), o.alpha, o.power );
   for( double change : changes_needed ) {
      a.needed.push_back( { change, runs_needed_rate( p, change, o.alpha, o.power ) } );
   }
   return a;
}

attribute_comparison compare_time( const std::vector< timed_run >& b, const std::vector< timed_run >& c, double limit, const options& o )
{
   attribute_comparison a;
   a.attribute = "time";
   a.better = better_for( "time", o );
   a.kind = test_kind::time;
   a.test = "log-rank";
   a.n_baseline = b.size();
   a.n_candidate = c.size();
   const double confidence = 1 - o.alpha;
   const km_curve kb = kaplan_meier( observations( b ), confidence );
   const km_curve kc = kaplan_meier( observations( c ), confidence );
   const median_estimate mb = km_median( kb );
   const median_estimate mc = km_median( kc );
   a.baseline = mb.median;
   a.baseline_ci = { mb.low, mb.high };
   a.candidate = mc.median;
   a.candidate_ci = { mc.low, mc.high };
   if( std::isfinite( mb.median ) && std::isfinite( mc.median ) && mb.median > 0 ) {
      a.change = mc.median / mb.median - 1;
   }
   else if( std::isfinite( mb.median ) && !std::isfinite( mc.median ) ) {
      a.change = infinity;
      a.notes.push_back( "fewer than half of the candidate's runs solved: its median is beyond the time limit" );
   }
   else if( !std::isfinite( mb.median ) && std::isfinite( mc.median ) ) {
      a.change = -infinity;
      a.notes.push_back( "fewer than half of the baseline's runs solved: its median is beyond the time limit" );
   }
   else {
      const double rb = restricted_mean( kb, limit );
      const double rc = restricted_mean( kc, limit );
      a.change = rb > 0 ? rc / rb - 1 : 0;
      a.notes.push_back( "fewer than half of the runs solved on both sides: the change is that of the mean time restricted to the time limit" );
   }
   a.change_ci = { nan, nan };
   const logrank_result lr = logrank( observations( b ), observations( c ) );
   a.p = lr.p;
   // Peto's one-step hazard ratio: exp((O - E) / V), interval exp((O - E) / V -+ z / sqrt(V)).
   if( lr.variance > 0 ) {
      const double z = two_sided_z( o.alpha );
      const double log_hr = ( lr.observed - lr.expected ) / lr.variance;
      a.shift = std::exp( log_hr );
      a.shift_ci = { std::exp( log_hr - z / std::sqrt( lr.variance ) ), std::exp( log_hr + z / std::sqrt( lr.variance ) ) };
   }
   else {
      a.shift = nan;
      a.shift_ci = { nan, nan };
   }
   a.cliffs_delta = nan;
   a.minimum_detectable = minimum_detectable_factor( b, b.size(), c.size(), o.alpha, o.power ) - 1;
   for( double change : changes_needed ) {
      a.needed.push_back( { change, runs_needed_time( b, 1 + change, o.alpha, o.power ) } );
   }
   return a;
}

attribute_comparison compare_numeric( const std::string& name, const std::vector< double >& b, const std::vector< double >& c, const options& o )
{
   attribute_comparison a;
   a.attribute = name;
   a.better = better_for( name, o );
   a.kind = test_kind::numeric;
   a.n_baseline = b.size();
   a.n_candidate = c.size();
   a.baseline = median_of( b );
   a.candidate = median_of( c );
   a.baseline_ci = a.candidate_ci = a.change_ci = { nan, nan };
   a.change = std::isfinite( a.baseline ) && a.baseline != 0 ? ( a.candidate - a.baseline ) / std::abs( a.baseline ) : nan;
   if( b.empty() || c.empty() ) {
      a.test = "Mann-Whitney U";
      a.shift = a.cliffs_delta = nan;
      a.shift_ci = { nan, nan };
      a.minimum_detectable = infinity;
      return a;
   }
   const auto [ bmin, bmax ] = std::minmax_element( b.begin(), b.end() );
   const auto [ cmin, cmax ] = std::minmax_element( c.begin(), c.end() );
   a.constant = *bmin == *bmax && *cmin == *cmax && *bmin == *cmin;
   if( a.constant ) {
      a.notes.push_back( "every run of both sides has the value " + std::to_string( *bmin ) + ": nothing to test" );
   }
   const mann_whitney_result mw = mann_whitney( b, c );
   a.test = mw.exact ? "Mann-Whitney U (exact)" : "Mann-Whitney U (normal, tie-corrected)";
   a.p = mw.p;
   a.cliffs_delta = cliffs_delta( mw );
   const shift_estimate hl = hodges_lehmann( b, c, 1 - o.alpha );
   a.shift = hl.estimate;
   a.shift_ci = hl.ci;
   a.minimum_detectable = minimum_detectable_shift( b, a.baseline, b.size(), c.size(), o.alpha, o.power );
   for( double change : changes_needed ) {
      a.needed.push_back( { change, runs_needed_shift( b, a.baseline, change, o.alpha, o.power ) } );
   }
   return a;
}

// The sign of the change for the verdict: +1 = worse, -1 = better, 0 = none.
int badness( const attribute_comparison& a )
{
   double signed_change = 0;
   switch( a.kind ) {
      case test_kind::rate:
         signed_change = a.change;
         break;
      case test_kind::time:
         signed_change = a.shift < 1 ? 1 : a.shift > 1 ? -1 : 0;   // a hazard ratio below 1 = slower
         break;
      case test_kind::numeric:
         signed_change = a.shift;
         break;
   }
   const int s = signed_change > 0 ? 1 : signed_change < 0 ? -1 : 0;
   return a.better == direction::lower_is_better ? s : a.better == direction::higher_is_better ? -s : 0;
}

bool beyond_threshold( const attribute_comparison& a, const threshold& t, int bad )
{
   double magnitude = 0;
   if( a.kind == test_kind::rate ) {
      magnitude = t.points ? std::abs( a.change ) : ( a.baseline > 0 ? std::abs( a.change ) / a.baseline : infinity );
   }
   else {
      if( std::isnan( a.change ) ) {
         return true;   // no relative scale (median 0): significance alone
      }
      // The change must point the same way as the test's estimate.
      const int sign = a.change > 0 ? 1 : a.change < 0 ? -1 : 0;
      const int worse = a.better == direction::lower_is_better ? sign : -sign;
      if( worse != bad ) {
         return false;
      }
      magnitude = std::abs( a.change );
   }
   return magnitude >= t.value;
}

}  // namespace

result compare( const input& baseline, const input& candidate, const options& o )
{
   if( !( o.alpha > 0 && o.alpha < 1 ) ) {
      throw compare_error( compare_error::kind::usage, "--alpha must be between 0 and 1" );
   }
   result r;
   r.baseline_label = baseline.label.empty() ? "baseline" : baseline.label;
   r.candidate_label = candidate.label.empty() ? "candidate" : candidate.label;
   r.used = o;
   const auto db_b = open( baseline.database );
   std::unique_ptr< database > db_c_owned;
   const database* db_c = db_b.get();
   if( candidate.database != baseline.database ) {
      db_c_owned = open( candidate.database );
      db_c = db_c_owned.get();
   }
   const bool pairing = !o.planner_pair.first.empty();
   auto sb = collect( *db_b, baseline.select, o, pairing ? o.planner_pair.first : std::string() );
   auto sc = collect( *db_c, candidate.select, o, pairing ? o.planner_pair.second : std::string() );
   if( sb.empty() ) {
      throw compare_error( compare_error::kind::invalid, "no runs in the baseline selection" );
   }
   if( sc.empty() ) {
      throw compare_error( compare_error::kind::invalid, "no runs in the candidate selection" );
   }
   const auto wanted = [ & ]( const std::string& column ) { return o.attributes.empty() || std::find( o.attributes.begin(), o.attributes.end(), column ) != o.attributes.end(); };
   for( const auto& [ key, b ] : sb ) {
      const auto it = sc.find( key );
      const std::string shown = key.first + ( key.second.empty() ? "" : " / " + key.second );
      if( it == sc.end() ) {
         r.unmatched.push_back( shown + ": only in the " + r.baseline_label );
         continue;
      }
      const side_runs& c = it->second;
      group_comparison g;
      g.experiment = key.first;
      g.baseline_planner = pairing ? o.planner_pair.first : key.second;
      g.candidate_planner = pairing ? o.planner_pair.second : key.second;
      g.baseline_runs = b.runs.size();
      g.candidate_runs = c.runs.size();
      if( const std::string diff = settings_difference( b, c ); !diff.empty() ) {
         g.notes.push_back( "planner settings differ: " + diff );
      }
      // Success.
      const database& dbb = *b.db;
      const database& dbc = *c.db;
      if( dbb.solved_attribute && dbc.solved_attribute && wanted( "solved" ) ) {
         std::vector< double > vb;
         std::vector< double > vc;
         for( std::size_t run : b.runs ) {
            if( const double v = value_of( b, *dbb.solved_attribute, run ); !std::isnan( v ) ) {
               vb.push_back( v );
            }
         }
         for( std::size_t run : c.runs ) {
            if( const double v = value_of( c, *dbc.solved_attribute, run ); !std::isnan( v ) ) {
               vc.push_back( v );
            }
         }
         g.attributes.push_back( compare_rate( "solved", vb, vc, o ) );
      }
      // Time to solve, censored.
      if( dbb.time_attribute && dbc.time_attribute && wanted( "time" ) ) {
         const auto tb = timed_runs( b );
         const auto tc = timed_runs( c );
         for( const auto& t : tb ) {
            g.time_limit = std::max( g.time_limit, t.limit );
         }
         for( const auto& t : tc ) {
            g.time_limit = std::max( g.time_limit, t.limit );
         }
         g.attributes.push_back( compare_time( tb, tc, g.time_limit, o ) );
         g.baseline_times = observations( tb );
         g.candidate_times = observations( tc );
      }
      // Every other attribute both sides have.
      for( std::size_t ab = 0; ab < dbb.attributes.size(); ++ab ) {
         const auto& attribute = dbb.attributes[ ab ];
         if( ( dbb.solved_attribute && ab == *dbb.solved_attribute ) || ( dbb.time_attribute && ab == *dbb.time_attribute ) || !wanted( attribute.column ) ) {
            continue;
         }
         const auto ac = attribute_index( dbc, attribute.column );
         if( !ac ) {
            continue;
         }
         const auto kind = attribute.kind == attribute_kind::empty ? dbc.attributes[ *ac ].kind : attribute.kind;
         if( kind != attribute_kind::numeric && kind != attribute_kind::boolean ) {
            continue;
         }
         std::vector< double > vb;
         std::vector< double > vc;
         for( std::size_t run : b.runs ) {
            if( const double v = value_of( b, ab, run ); !std::isnan( v ) ) {
               vb.push_back( v );
            }
         }
         for( std::size_t run : c.runs ) {
            if( const double v = value_of( c, *ac, run ); !std::isnan( v ) ) {
               vc.push_back( v );
            }
         }
         if( vb.empty() && vc.empty() ) {
            continue;
         }
         auto row = kind == attribute_kind::boolean ? compare_rate( attribute.column, vb, vc, o ) : compare_numeric( attribute.column, vb, vc, o );
         if( vb.size() < b.runs.size() || vc.size() < c.runs.size() ) {
            row.notes.push_back( "measured on " + std::to_string( vb.size() ) + " of " + std::to_string( b.runs.size() ) + " baseline and " + std::to_string( vc.size() ) + " of " +
                                 std::to_string( c.runs.size() ) + " candidate runs (the runs that have a value)" );
         }
         g.attributes.push_back( std::move( row ) );
      }
      r.groups.push_back( std::move( g ) );
   }
   for( const auto& [ key, c ] : sc ) {
      if( sb.count( key ) == 0 ) {
         r.unmatched.push_back( key.first + ( key.second.empty() ? "" : " / " + key.second ) + ": only in the " + r.candidate_label );
      }
   }

   // Directions, the family, the correction, the verdicts.
   std::vector< double > family;
   std::vector< attribute_comparison* > members;
   for( auto& g : r.groups ) {
      for( auto& a : g.attributes ) {
         if( a.n_baseline < o.min_runs || a.n_candidate < o.min_runs ) {
            a.outcome = verdict::not_enough_runs;
         }
         else if( a.better == direction::none ) {
            a.outcome = verdict::not_judged;
         }
         else if( a.constant ) {
            a.outcome = verdict::no_change;
         }
         else {
            a.in_family = true;
            family.push_back( a.p );
            members.push_back( &a );
         }
         a.p_adjusted = a.p;
      }
   }
   const std::vector< double > adjusted = adjust_p_values( family, o.adjust );
   r.tests = family.size();
   for( std::size_t i = 0; i < members.size(); ++i ) {
      attribute_comparison& a = *members[ i ];
      a.p_adjusted = adjusted[ i ];
      const int bad = badness( a );
      if( a.p_adjusted >= o.alpha ) {
         a.outcome = verdict::no_change;
      }
      else if( !beyond_threshold( a, threshold_for( o, a.attribute, a.kind == test_kind::rate ), bad ) || bad == 0 ) {
         a.outcome = verdict::within_threshold;
      }
      else {
         a.outcome = bad > 0 ? verdict::regression : verdict::improvement;
      }
      r.regressions += a.outcome == verdict::regression ? 1 : 0;
      r.improvements += a.outcome == verdict::improvement ? 1 : 0;
   }
   return r;
}

}  // namespace benchlog::compare
