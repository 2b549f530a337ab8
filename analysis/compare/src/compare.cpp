// The comparison: reading both sides, matching experiments and planners, one row
// per attribute, the correction over the family and the verdicts.
// Long because the three tests' row builders (rate, time, numeric) share the side's
// run selection and the verdict rules kept here in one anonymous namespace; the
// statistics themselves are in ranks/survival/proportions.cpp. The next split is the
// row builders into their own file behind a detail header.
#include "benchlog/compare.hpp"

#include <algorithm>
#include <cstdio>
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
#include "identity.hpp"

namespace benchlog::compare {

namespace {

using report::detail::attribute_kind;
using report::detail::database;
using report::detail::experiment_set;

constexpr double nan = std::numeric_limits< double >::quiet_NaN();
constexpr double infinity = std::numeric_limits< double >::infinity();
const double changes_needed[] = { 0.10, 0.25, 0.50 };
// Runs of the two sides this far apart are said to be hours or days apart.
constexpr double far_apart_seconds = 3600;
// The A/A false-alarm rate measured by bench/compare_aa.sh (spec/compare.md).
constexpr const char* aa_false_alarms = "26 of 90";

struct side_runs {
   const database* db = nullptr;
   std::vector< std::size_t > runs;   // run indices
   std::set< std::size_t > experiments;
   std::set< std::string > planners;   // labels
   std::set< std::string > settings;
};

using group_key = std::pair< std::string, std::string >;   // experiment, planner ("" when pairing two planners)

std::unique_ptr< database > open( const std::string& path, const report::detail::load_options& options )
{
   try {
      return std::make_unique< database >( path, options );
   }
   catch( const report::report_error& e ) {
      throw compare_error( e.error_kind(), e.what() );   // the reader throws io or invalid
   }
}

std::string number_text( double v )
{
   char buffer[ 32 ];
   std::snprintf( buffer, sizeof buffer, "%g", v );
   return buffer;
}

std::string listed( const std::set< std::string >& values, std::size_t most = 20 )
{
   std::string out;
   std::size_t i = 0;
   for( const auto& v : values ) {
      if( i++ == most ) {
         return out + ", ... (" + std::to_string( values.size() ) + " in all)";
      }
      out += ( out.empty() ? "" : ", " ) + ( v.empty() ? std::string( "''" ) : v );
   }
   return out.empty() ? std::string( "none" ) : out;
}

std::vector< bool > selected_experiments( const database& db, const selection& s, const options& o )
{
   std::vector< int > columns;
   for( const auto& [ column, value ] : s.where ) {
      const auto it = std::find( db.experiment_columns.begin(), db.experiment_columns.end(), column );
      if( it == db.experiment_columns.end() ) {
         throw compare_error( compare_error::kind::usage, db.path + ": no experiments column '" + column + "' (columns: " +
                                                              listed( std::set< std::string >( db.experiment_columns.begin(), db.experiment_columns.end() ), 100 ) + ")" );
      }
      const auto c = static_cast< std::size_t >( it - db.experiment_columns.begin() );
      std::set< std::string > values;
      for( const auto& ex : db.experiments ) {
         if( ex.cells[ c ] ) {
            values.insert( *ex.cells[ c ] );
         }
      }
      if( values.count( value ) == 0 ) {
         throw compare_error( compare_error::kind::usage, db.path + ": no experiment has " + column + "=" + value + " (values of " + column + ": " + listed( values ) + ")" );
      }
      columns.push_back( static_cast< int >( c ) );
   }
   std::set< std::string > names;
   for( const auto& ex : db.experiments ) {
      names.insert( ex.name );
   }
   for( const auto& wanted : o.experiments ) {
      if( names.count( wanted ) == 0 ) {
         throw compare_error( compare_error::kind::usage, db.path + ": no experiment named '" + wanted + "' (experiments: " + listed( names ) + ")" );
      }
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

// A planner given by the user: its label (RRT) or its stored name (geometric_RRT).
std::string resolve_planner( const database& db, const std::string& wanted )
{
   std::set< std::string > labels;
   for( const auto& p : db.planners ) {
      labels.insert( p.label );
   }
   if( labels.count( wanted ) > 0 ) {
      return wanted;
   }
   for( const char* prefix : { "geometric_", "control_" } ) {
      const std::string pre( prefix );
      if( wanted.compare( 0, pre.size(), pre ) == 0 && labels.count( wanted.substr( pre.size() ) ) > 0 ) {
         return wanted.substr( pre.size() );
      }
   }
   throw compare_error( compare_error::kind::usage, db.path + ": no planner '" + wanted + "' (planners: " + listed( labels, 100 ) + ")" );
}

// The planner's class: its label without the parameters of benchlog-produce's
// "RRTConnect[range=0.05]".
std::string planner_class( const std::string& label )
{
   const auto bracket = label.find( '[' );
   if( bracket == std::string::npos || bracket == 0 || label.back() != ']' || label.find( '=', bracket ) == std::string::npos ) {
      return label;   // MoveIt's "OMPL_right_arm[RRTkConfigDefault]" names a planner, not parameters
   }
   return label.substr( 0, bracket );
}

// Attributes a user acts on, judged by default: success, time to solve, and the
// solution's length or cost. The others with --attribute all (or by name).
bool judged_by_default( const std::string& column )
{
   const auto ends_with = [ & ]( const std::string& tail ) { return column.size() >= tail.size() && column.compare( column.size() - tail.size(), tail.size(), tail ) == 0; };
   return column == "solved" || column == "success" || column == "time" || column == "total_time" || column == "solution_length" || column == "simplified_solution_length" || column == "best_cost" ||
          column == "cost" || ends_with( "_cost" );
}

// Measured in seconds of wall-clock: depends on the machine and what else runs on it.
bool wall_clock( const std::string& column )
{
   return column == "time" || column == "total_time" || ( column.size() > 5 && column.compare( column.size() - 5, 5, "_time" ) == 0 );
}

std::map< group_key, side_runs > collect( const database& db, const std::vector< bool >& keep, const std::vector< std::string >& labels, const std::string& only_planner )
{
   std::map< group_key, side_runs > out;
   for( std::size_t r = 0; r < db.run_ids.size(); ++r ) {
      const std::size_t e = db.run_experiment[ r ];
      const auto& planner = db.planners[ db.run_planner[ r ] ];
      if( !keep[ e ] || ( !only_planner.empty() && planner.label != only_planner ) ) {
         continue;
      }
      auto& side = out[ { labels[ e ], only_planner.empty() ? planner.label : std::string() } ];
      side.db = &db;
      side.runs.push_back( r );
      side.experiments.insert( e );
      side.planners.insert( planner.label );
      side.settings.insert( planner.settings.begin(), planner.settings.end() );
   }
   return out;
}

// Each setting's distinct values over the planner's configurations: "0.05|0.2".
std::map< std::string, std::string > parse_settings( const std::set< std::string >& texts )
{
   std::map< std::string, std::set< std::string > > values;
   for( const auto& text : texts ) {
      for( const auto& [ key, value ] : report::detail::planner_settings( text ) ) {
         values[ key ].insert( value );
      }
   }
   std::map< std::string, std::string > out;
   for( const auto& [ key, set ] : values ) {
      for( const auto& v : set ) {
         out[ key ] += ( out[ key ].empty() ? "" : "|" ) + v;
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

// One matched experiment and planner: a row per wanted attribute both sides have.
template< typename Wanted >
void compare_group( group_comparison& g, const side_runs& b, const side_runs& c, const options& o, Wanted wanted )
{
   g.baseline_runs = b.runs.size();
   g.candidate_runs = c.runs.size();
   if( const std::string diff = settings_difference( b, c ); !diff.empty() ) {
      g.notes.push_back( "planner settings differ: " + diff );
   }
   const database& dbb = *b.db;
   const database& dbc = *c.db;
   const auto values = []( const side_runs& s, std::size_t attribute ) {
      std::vector< double > v;
      v.reserve( s.runs.size() );
      for( std::size_t run : s.runs ) {
         if( const double x = value_of( s, attribute, run ); !std::isnan( x ) ) {
            v.push_back( x );
         }
      }
      return v;
   };
   // Success.
   if( dbb.solved_attribute && dbc.solved_attribute && wanted( "solved" ) ) {
      g.attributes.push_back( compare_rate( "solved", values( b, *dbb.solved_attribute ), values( c, *dbc.solved_attribute ), o ) );
   }
   // Time to solve, each run censored at its own experiment's time limit.
   if( dbb.time_attribute && dbc.time_attribute && wanted( "time" ) ) {
      const auto tb = timed_runs( b );
      const auto tc = timed_runs( c );
      // The experiments' limits (a run may overrun its limit: RRT* stops after it).
      std::set< double > limits;
      for( const side_runs* side : { &b, &c } ) {
         for( std::size_t e : side->experiments ) {
            if( const double l = side->db->experiments[ e ].time_limit; std::isfinite( l ) && l > 0 ) {
               limits.insert( l );
            }
         }
      }
      double horizon = 0;   // for the restricted mean: the longest run or limit
      for( const auto* side : { &tb, &tc } ) {
         for( const auto& t : *side ) {
            horizon = std::max( horizon, t.limit );
         }
      }
      g.time_limit = limits.empty() ? horizon : *limits.rbegin();
      g.attributes.push_back( compare_time( tb, tc, horizon, o ) );
      if( limits.size() > 1 ) {
         std::string list;
         for( double l : limits ) {
            list += ( list.empty() ? "" : ", " ) + number_text( l ) + " s";
         }
         g.attributes.back().notes.push_back( "time limits differ (" + list + "): each run is censored at its own experiment's limit" );
      }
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
      const std::vector< double > vb = values( b, ab );
      const std::vector< double > vc = values( c, *ac );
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
}

// Every attribute a user may name: solved, time and the run columns of either side.
std::set< std::string > attribute_names( const database& b, const database& c )
{
   std::set< std::string > out{ "all" };
   for( const database* db : { &b, &c } ) {
      if( db->solved_attribute ) {
         out.insert( "solved" );
      }
      if( db->time_attribute ) {
         out.insert( "time" );
      }
      for( const auto& a : db->attributes ) {
         out.insert( a.column );
      }
   }
   return out;
}

std::string normalised_attribute( std::string name )
{
   std::replace( name.begin(), name.end(), ' ', '_' );
   return name;
}

std::string duration( double seconds )
{
   const double h = seconds / 3600;
   return h >= 48 ? std::to_string( static_cast< long >( h / 24 ) ) + " days" : h >= 1 ? std::to_string( static_cast< long >( h ) ) + " h" : std::to_string( static_cast< long >( seconds / 60 ) ) + " min";
}

// Wall-clock attributes measured on other hosts, or far apart in time on one host,
// differ for reasons other than the planner: say so.
void wall_clock_warnings( result& r, const database& db_b, const std::set< std::size_t >& eb, const database& db_c, const std::set< std::size_t >& ec )
{
   std::set< std::string > clocks;
   for( const auto& g : r.groups ) {
      for( const auto& a : g.attributes ) {
         if( wall_clock( a.attribute ) ) {
            clocks.insert( a.attribute );
         }
      }
   }
   if( clocks.empty() || ( &db_b == &db_c && eb == ec ) ) {
      return;
   }
   const auto ob = report::detail::origin_of( db_b, std::vector< std::size_t >( eb.begin(), eb.end() ) );
   const auto oc = report::detail::origin_of( db_c, std::vector< std::size_t >( ec.begin(), ec.end() ) );
   std::string names;
   for( const auto& c : clocks ) {
      names += ( names.empty() ? "" : ", " ) + c;
   }
   if( !ob.hosts.empty() && !oc.hosts.empty() && ob.hosts != oc.hosts ) {
      r.warnings.push_back( "wall-clock attributes (" + names + ") compared across different hosts (" + listed( ob.hosts, 3 ) + " against " + listed( oc.hosts, 3 ) +
                            "): a change may be the machines'" );
   }
   else if( !std::isnan( ob.first_date ) && !std::isnan( oc.first_date ) ) {
      // Runs of one side all before the other's: what else ran on the machine differs.
      const double apart = std::max( oc.first_date - ob.last_end, ob.first_date - oc.last_end );
      if( apart > -1 ) {   // dates have whole seconds: spans overlapping by less are one after the other
         r.warnings.push_back( "wall-clock attributes (" + names + ") compared across runs made at different times (" + ( apart >= far_apart_seconds ? duration( apart ) + " apart" : std::string( "one after the other" ) ) +
                               "): in an A/A test on a busy machine (the same benchlog-produce command twice, spec/compare.md) " + aa_false_alarms +
                               " wall-clock verdicts were false alarms; interleave the runs, or raise the threshold (--threshold time=50%)" );
      }
   }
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
   std::vector< std::string > attributes;
   for( const auto& a : o.attributes ) {
      attributes.push_back( normalised_attribute( a ) );
   }
   const bool all = std::find( attributes.begin(), attributes.end(), "all" ) != attributes.end();
   const auto wanted = [ & ]( const std::string& column ) {
      return all || ( attributes.empty() ? judged_by_default( column ) : std::find( attributes.begin(), attributes.end(), column ) != attributes.end() );
   };
   // Read only what is compared: the runs of the two selections, the values of the
   // wanted attributes (and of solved and time under their every name), no progress.
   const bool same = candidate.database == baseline.database;
   const auto loading = [ & ]( const std::vector< const selection* >& sides ) {
      report::detail::load_options l;
      l.progress = false;
      l.values = [ & ]( const std::string& column ) {
         return column == "solved" || column == "success" || column == "time" || column == "total_time" || wanted( column );
      };
      l.experiments = [ &o, sides ]( const database& db ) {
         std::vector< bool > keep( db.experiments.size(), false );
         try {
            for( const selection* side : sides ) {
               const auto k = selected_experiments( db, *side, o );
               for( std::size_t e = 0; e < keep.size(); ++e ) {
                  keep[ e ] = keep[ e ] || k[ e ];
               }
            }
         }
         catch( const compare_error& ) {
            return std::vector< bool >();   // every run: the error is reported below, in its order
         }
         return keep;
      };
      return l;
   };
   const auto db_b = open( baseline.database, same ? loading( { &baseline.select, &candidate.select } ) : loading( { &baseline.select } ) );
   std::unique_ptr< database > db_c_owned;
   const database* db_c = db_b.get();
   if( !same ) {
      db_c_owned = open( candidate.database, loading( { &candidate.select } ) );
      db_c = db_c_owned.get();
   }
   // Every name the user gave must exist: a typo is a usage error, never an empty pass.
   const std::set< std::string > known_attributes = attribute_names( *db_b, *db_c );
   for( std::size_t i = 0; i < attributes.size(); ++i ) {
      if( known_attributes.count( attributes[ i ] ) == 0 ) {
         throw compare_error( compare_error::kind::usage, "no attribute '" + o.attributes[ i ] + "' (attributes: " + listed( known_attributes, 200 ) + ")" );
      }
   }
   const bool pairing = !o.planner_pair.first.empty();
   const std::string planner_b = pairing ? resolve_planner( *db_b, o.planner_pair.first ) : std::string();
   const std::string planner_c = pairing ? resolve_planner( *db_c, o.planner_pair.second ) : std::string();
   std::vector< bool > keep_b = selected_experiments( *db_b, baseline.select, o );
   std::vector< bool > keep_c = selected_experiments( *db_c, candidate.select, o );
   if( pairing ) {
      // Only the experiments that ran the side's planner tell its problems apart.
      const auto ran = []( const database& db, std::vector< bool >& keep, const std::string& planner ) {
         std::vector< bool > has( keep.size(), false );
         for( std::size_t run = 0; run < db.run_ids.size(); ++run ) {
            has[ db.run_experiment[ run ] ] = has[ db.run_experiment[ run ] ] || db.planners[ db.run_planner[ run ] ].label == planner;
         }
         for( std::size_t e = 0; e < keep.size(); ++e ) {
            keep[ e ] = keep[ e ] && has[ e ];
         }
      };
      ran( *db_b, keep_b, planner_b );
      ran( *db_c, keep_c, planner_c );
   }
   // Experiments that share a name but not their identity are kept apart (labelled),
   // unless pooled; the columns the sides are selected on are not part of the label.
   std::set< std::string > excluded;
   for( const auto* s : { &baseline.select, &candidate.select } ) {
      for( const auto& [ column, value ] : s->where ) {
         excluded.insert( column );
      }
   }
   const auto labels = report::detail::experiment_labels( { { db_b.get(), keep_b }, { db_c, keep_c } }, excluded, o.pool );
   auto sb = collect( *db_b, keep_b, labels[ 0 ], planner_b );
   auto sc = collect( *db_c, keep_c, labels[ 1 ], planner_c );
   if( sb.empty() ) {
      throw compare_error( compare_error::kind::invalid, "no runs in the baseline selection" );
   }
   if( sc.empty() ) {
      throw compare_error( compare_error::kind::invalid, "no runs in the candidate selection" );
   }
   // Planners that differ only in parameters (RRTConnect, RRTConnect[range=0.05]) are
   // paired when each side has exactly one planner of that class in the experiment.
   std::vector< std::pair< group_key, group_key > > pairs;
   std::set< group_key > paired_b;
   std::set< group_key > paired_c;
   for( const auto& [ key, b ] : sb ) {
      if( sc.count( key ) > 0 ) {
         pairs.push_back( { key, key } );
         paired_b.insert( key );
         paired_c.insert( key );
      }
   }
   if( !pairing ) {
      const auto of_class = []( const std::map< group_key, side_runs >& side, const std::string& experiment, const std::string& cls ) {
         std::vector< group_key > out;
         for( const auto& [ key, runs ] : side ) {
            if( key.first == experiment && planner_class( key.second ) == cls ) {
               out.push_back( key );
            }
         }
         return out;
      };
      for( const auto& [ key, b ] : sb ) {
         if( paired_b.count( key ) > 0 ) {
            continue;
         }
         const auto mine = of_class( sb, key.first, planner_class( key.second ) );
         const auto theirs = of_class( sc, key.first, planner_class( key.second ) );
         if( mine.size() == 1 && theirs.size() == 1 && paired_c.count( theirs.front() ) == 0 ) {
            pairs.push_back( { key, theirs.front() } );
            paired_b.insert( key );
            paired_c.insert( theirs.front() );
         }
      }
   }
   std::sort( pairs.begin(), pairs.end() );
   std::set< std::size_t > experiments_b;
   std::set< std::size_t > experiments_c;
   for( const auto& [ kb, kc ] : pairs ) {
      const side_runs& b = sb.at( kb );
      const side_runs& c = sc.at( kc );
      group_comparison g;
      g.experiment = kb.first;
      g.baseline_planner = pairing ? planner_b : kb.second;
      g.candidate_planner = pairing ? planner_c : kc.second;
      if( kb.second != kc.second ) {
         g.notes.push_back( kb.second + " vs " + kc.second + ": paired by class" );
      }
      if( o.pool ) {
         for( const side_runs* side : { &b, &c } ) {
            const auto fields = report::detail::differing_fields( *side->db, std::vector< std::size_t >( side->experiments.begin(), side->experiments.end() ), excluded );
            if( !fields.empty() ) {
               std::string list;
               for( const auto& f : fields ) {
                  list += ( list.empty() ? "" : ", " ) + f;
               }
               g.notes.push_back( "pooled (--pool): " + std::to_string( side->experiments.size() ) + " experiments of the " + ( side == &b ? r.baseline_label : r.candidate_label ) +
                                  " that differ in " + list );
            }
         }
      }
      experiments_b.insert( b.experiments.begin(), b.experiments.end() );
      experiments_c.insert( c.experiments.begin(), c.experiments.end() );
      compare_group( g, b, c, o, wanted );
      r.groups.push_back( std::move( g ) );
   }
   for( const auto& [ key, b ] : sb ) {
      if( paired_b.count( key ) == 0 ) {
         r.unmatched.push_back( key.first + ( key.second.empty() ? "" : " / " + key.second ) + ": only in the " + r.baseline_label );
      }
   }
   for( const auto& [ key, c ] : sc ) {
      if( paired_c.count( key ) == 0 ) {
         r.unmatched.push_back( key.first + ( key.second.empty() ? "" : " / " + key.second ) + ": only in the " + r.candidate_label );
      }
   }
   if( attributes.empty() ) {
      std::set< std::string > others;
      for( const database* db : std::initializer_list< const database* >{ db_b.get(), db_c } ) {
         for( const auto& a : db->attributes ) {
            if( !judged_by_default( a.column ) && ( a.kind == attribute_kind::numeric || a.kind == attribute_kind::boolean ) ) {
               others.insert( a.column );
            }
         }
      }
      if( !others.empty() ) {
         r.notes.push_back( std::to_string( others.size() ) + " other attributes not compared (--attribute all, or --attribute NAME)" );
      }
   }
   wall_clock_warnings( r, *db_b, experiments_b, *db_c, experiments_c );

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
   // A gate that tested nothing must not pass: say why.
   if( r.groups.empty() ) {
      r.nothing_compared = "no experiment and planner in common between the " + r.baseline_label + " and the " + r.candidate_label + " (see 'not compared'; --planners A,B pairs two planners)";
   }
   else if( r.tests == 0 ) {
      std::size_t rows = 0;
      for( const auto& g : r.groups ) {
         rows += g.attributes.size();
      }
      r.nothing_compared = rows == 0 ? std::string( "none of the attributes asked for is in both sides' runs" )
                                     : "none of the " + std::to_string( rows ) + " rows could give a verdict (fewer than --min-runs " + std::to_string( o.min_runs ) + " runs a side, constant, or no direction)";
   }
   return r;
}

}  // namespace benchlog::compare
