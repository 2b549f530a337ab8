#include "benchlog/report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "database.hpp"
#include "plots.hpp"
#include "svg.hpp"
#include "statistics.hpp"
#include "text.hpp"

namespace benchlog::report {

namespace {

using namespace detail;

constexpr double nan = std::numeric_limits< double >::quiet_NaN();
constexpr std::size_t max_progress_bins = 200;
constexpr std::size_t max_block_chars = 20000;  // setup and cpuinfo texts can be huge (MoveIt scenes)

std::string h( std::string_view text )
{
   return escape( text );
}

std::string normalised( std::string name )
{
   std::replace( name.begin(), name.end(), ' ', '_' );
   return name;
}

// Digit-aware version order ("1.10" after "1.9"), as Planner Arena sorts versions.
bool version_less( const std::string& a, const std::string& b )
{
   std::size_t i = 0;
   std::size_t j = 0;
   const auto digit = []( char c ) { return c >= '0' && c <= '9'; };
   while( i < a.size() && j < b.size() ) {
      if( digit( a[ i ] ) && digit( b[ j ] ) ) {
         std::size_t ie = i;
         std::size_t je = j;
         while( ie < a.size() && digit( a[ ie ] ) ) {
            ++ie;
         }
         while( je < b.size() && digit( b[ je ] ) ) {
            ++je;
         }
         std::string na = a.substr( i, ie - i );
         std::string nb = b.substr( j, je - j );
         na.erase( 0, std::min( na.find_first_not_of( '0' ), na.size() - 1 ) );
         nb.erase( 0, std::min( nb.find_first_not_of( '0' ), nb.size() - 1 ) );
         if( na.size() != nb.size() ) {
            return na.size() < nb.size();
         }
         if( na != nb ) {
            return na < nb;
         }
         i = ie;
         j = je;
         continue;
      }
      if( a[ i ] != b[ j ] ) {
         return a[ i ] < b[ j ];
      }
      ++i;
      ++j;
   }
   return a.size() - i < b.size() - j;
}

std::string version_label( const std::string& version )
{
   if( version.empty() ) {
      return "(no version)";
   }
   // OMPL 1.5.0-1.5.2 release builds write "OMPL version " without a number.
   const std::string suffix = " version";
   if( version.size() > suffix.size() && version.compare( version.size() - suffix.size(), suffix.size(), suffix ) == 0 ) {
      return version + " (no number)";
   }
   return version;
}

std::string unit_suffix( const std::string& column )
{
   const std::string unit = attribute_unit( column );
   return unit.empty() ? std::string() : " (" + unit + ")";
}

// Colours of the status enum by meaning; other enums get a generic palette.
std::string category_colour( const std::string& description, std::size_t index )
{
   static const std::map< std::string, const char* > status = {
      { "exact solution", "#009E73" }, { "approximate solution", "#E69F00" }, { "timeout", "#56B4E9" },
      { "crash", "#D55E00" }, { "invalid start", "#CC79A7" }, { "invalid goal", "#882255" },
      { "unrecognized goal type", "#332288" }, { "unknown status", "#999999" }, { "aborted", "#AA4499" },
      { "infeasible", "#44AA99" }
   };
   static const char* const generic[] = { "#4477AA", "#EE6677", "#228833", "#CCBB44", "#66CCEE", "#AA3377", "#BBBBBB", "#332288" };
   std::string key = description;
   for( char& c : key ) {
      c = static_cast< char >( std::tolower( static_cast< unsigned char >( c ) ) );
   }
   const auto it = status.find( key );
   return it != status.end() ? it->second : generic[ index % std::size( generic ) ];
}

// Experiments sharing a name form one problem, as in Planner Arena.
struct problem {
   std::string name;
   std::vector< std::size_t > experiments;   // indices into database::experiments
   std::vector< std::size_t > runs;          // all versions
   std::vector< std::string > versions;      // sorted
   std::string shown_version;                // the newest: the performance views show it
   std::vector< std::size_t > shown_runs;
   std::vector< std::size_t > planners;      // with runs in the shown version, global order
   std::map< std::size_t, std::vector< std::size_t > > planner_runs;  // shown runs per planner
};

// Progress aggregated while streaming the table: per problem, planner, column and bin.
struct progress_aggregate {
   double bin_width = 0;     // bin k is centred on k * bin_width
   std::size_t bin_count = 0;
   // [planner][column][bin]
   std::map< std::size_t, std::vector< std::vector< moments > > > bins;
   std::map< std::size_t, std::size_t > runs_with_data;  // per planner
};

class report_builder {
public:
   report_builder( const database& db, const report_options& options )
      : m_db( db ),
        m_options( options )
   {}

   std::string build();

private:
   void make_problems();
   void resolve_attributes();
   void aggregate_progress();

   void write_head();
   void write_problem( std::size_t index, const problem& p );
   void write_summary( const problem& p );
   void write_ecdf( const problem& p );
   void write_attributes( const problem& p );
   void write_progress( std::size_t index, const problem& p );
   void write_regression( const problem& p );
   void write_setup( const problem& p );
   void write_notes();

   [[nodiscard]] bool attribute_selected( const std::string& column ) const;
   [[nodiscard]] std::vector< double > usable_values( const run_attribute& a, const std::vector< std::size_t >& runs ) const;
   [[nodiscard]] std::string legend( const problem& p ) const;

   const database& m_db;
   const report_options& m_options;
   std::vector< problem > m_problems;
   std::set< std::string > m_selected_attributes;  // normalised names; empty = all
   std::map< std::size_t, progress_aggregate > m_progress;  // per problem index
   std::string m_out;
};

std::vector< double > report_builder::usable_values( const run_attribute& a, const std::vector< std::size_t >& runs ) const
{
   std::vector< double > out;
   out.reserve( runs.size() );
   for( auto r : runs ) {
      const double v = a.values[ r ];
      if( is_usable( v ) ) {
         out.push_back( v );
      }
   }
   return out;
}

bool report_builder::attribute_selected( const std::string& column ) const
{
   return m_selected_attributes.empty() || m_selected_attributes.count( normalised( column ) ) > 0;
}

void report_builder::make_problems()
{
   std::map< std::string, std::size_t > by_name;
   std::vector< std::size_t > problem_of_experiment( m_db.experiments.size() );
   for( std::size_t e = 0; e < m_db.experiments.size(); ++e ) {
      const auto& name = m_db.experiments[ e ].name;
      auto [ it, inserted ] = by_name.emplace( name, m_problems.size() );
      if( inserted ) {
         m_problems.push_back( problem{} );
         m_problems.back().name = name;
      }
      m_problems[ it->second ].experiments.push_back( e );
      problem_of_experiment[ e ] = it->second;
   }
   if( !m_options.experiments.empty() ) {
      for( const auto& wanted : m_options.experiments ) {
         if( by_name.count( wanted ) == 0 ) {
            std::string known;
            for( const auto& p : m_problems ) {
               known += ( known.empty() ? "" : ", " ) + ( "'" + p.name + "'" );
            }
            throw report_error( report_error::kind::invalid, m_db.path + ": no experiment named '" + wanted + "' (experiments: " + ( known.empty() ? "none" : known ) + ")" );
         }
      }
   }
   for( std::size_t r = 0; r < m_db.run_ids.size(); ++r ) {
      m_problems[ problem_of_experiment[ m_db.run_experiment[ r ] ] ].runs.push_back( r );
   }
   for( auto& p : m_problems ) {
      std::set< std::string > versions;
      for( auto e : p.experiments ) {
         versions.insert( m_db.experiments[ e ].version );
      }
      p.versions.assign( versions.begin(), versions.end() );
      std::sort( p.versions.begin(), p.versions.end(), version_less );
      // The newest version that has runs, like Planner Arena's default selection.
      std::set< std::string > with_runs;
      for( auto r : p.runs ) {
         with_runs.insert( m_db.experiments[ m_db.run_experiment[ r ] ].version );
      }
      p.shown_version = p.versions.empty() ? std::string() : p.versions.back();
      for( auto it = p.versions.rbegin(); it != p.versions.rend(); ++it ) {
         if( with_runs.count( *it ) > 0 ) {
            p.shown_version = *it;
            break;
         }
      }
      for( auto r : p.runs ) {
         if( m_db.experiments[ m_db.run_experiment[ r ] ].version == p.shown_version ) {
            p.shown_runs.push_back( r );
            p.planner_runs[ m_db.run_planner[ r ] ].push_back( r );
         }
      }
      for( const auto& entry : p.planner_runs ) {
         p.planners.push_back( entry.first );
      }
   }
   if( !m_options.experiments.empty() ) {
      std::vector< problem > kept;
      for( auto& p : m_problems ) {
         if( std::find( m_options.experiments.begin(), m_options.experiments.end(), p.name ) != m_options.experiments.end() ) {
            kept.push_back( std::move( p ) );
         }
      }
      m_problems = std::move( kept );
   }
}

void report_builder::resolve_attributes()
{
   for( const auto& wanted : m_options.attributes ) {
      const std::string name = normalised( wanted );
      const bool run_attribute = std::any_of( m_db.attributes.begin(), m_db.attributes.end(), [ & ]( const auto& a ) { return normalised( a.column ) == name; } );
      const bool progress_attribute = std::any_of( m_db.progress_columns.begin(), m_db.progress_columns.end(), [ & ]( const auto& c ) { return normalised( c ) == name; } );
      if( !run_attribute && !progress_attribute ) {
         std::string known;
         for( const auto& a : m_db.attributes ) {
            known += ( known.empty() ? "" : ", " ) + a.column;
         }
         for( const auto& c : m_db.progress_columns ) {
            known += ( known.empty() ? "" : ", " ) + c + " (progress)";
         }
         throw report_error( report_error::kind::invalid, m_db.path + ": no attribute named '" + wanted + "' (attributes: " + ( known.empty() ? "none" : known ) + ")" );
      }
      m_selected_attributes.insert( name );
   }
}

void report_builder::aggregate_progress()
{
   if( m_db.progress_rows == 0 || m_db.progress_columns.empty() ) {
      return;
   }
   // Which problem shows each run (runs of other versions are not in the progress view).
   std::vector< std::size_t > problem_of_run( m_db.run_ids.size(), std::numeric_limits< std::size_t >::max() );
   const double period = m_db.progress_sample_period();
   for( std::size_t pi = 0; pi < m_problems.size(); ++pi ) {
      const auto& p = m_problems[ pi ];
      double max_time = 0;
      for( auto e : p.experiments ) {
         const auto it = m_db.progress_max_time.find( e );
         if( it != m_db.progress_max_time.end() && m_db.experiments[ e ].version == p.shown_version ) {
            max_time = std::max( max_time, it->second );
         }
      }
      if( !( max_time > 0 ) ) {
         continue;
      }
      for( auto r : p.shown_runs ) {
         problem_of_run[ r ] = pi;
      }
      auto& a = m_progress[ pi ];
      // One bin per sampling period, so each run has about one sample per bin.
      a.bin_width = std::isnan( period ) ? max_time / 50 : std::max( period, max_time / static_cast< double >( max_progress_bins ) );
      a.bin_count = static_cast< std::size_t >( std::round( max_time / a.bin_width ) ) + 1;
      for( auto planner : p.planners ) {
         a.bins[ planner ].assign( m_db.progress_columns.size(), std::vector< moments >( a.bin_count ) );
      }
   }
   const std::size_t columns = m_db.progress_columns.size();
   std::size_t current_run = std::numeric_limits< std::size_t >::max();
   std::vector< std::ptrdiff_t > current_bin( columns, -1 );
   std::vector< double > current_value( columns, nan );
   bool run_has_data = false;
   const auto flush = [ & ]() {
      if( current_run == std::numeric_limits< std::size_t >::max() ) {
         return;
      }
      auto& a = m_progress[ problem_of_run[ current_run ] ];
      auto& planner_bins = a.bins[ m_db.run_planner[ current_run ] ];
      for( std::size_t c = 0; c < columns; ++c ) {
         if( current_bin[ c ] >= 0 ) {
            planner_bins[ c ][ static_cast< std::size_t >( current_bin[ c ] ) ].add( current_value[ c ] );
            current_bin[ c ] = -1;
         }
      }
      if( run_has_data ) {
         ++a.runs_with_data[ m_db.run_planner[ current_run ] ];
      }
      run_has_data = false;
   };
   m_db.for_each_progress_row( [ & ]( std::size_t run, double time, const std::vector< double >& values ) {
      if( problem_of_run[ run ] == std::numeric_limits< std::size_t >::max() || time < 0 ) {
         return;
      }
      if( run != current_run ) {
         flush();
         current_run = run;
      }
      const auto& a = m_progress[ problem_of_run[ run ] ];
      const auto bin = static_cast< std::ptrdiff_t >( std::min< double >( static_cast< double >( a.bin_count - 1 ), std::round( time / a.bin_width ) ) );
      auto& planner_bins = m_progress[ problem_of_run[ run ] ].bins[ m_db.run_planner[ run ] ];
      for( std::size_t c = 0; c < columns; ++c ) {
         if( !is_usable( values[ c ] ) ) {
            continue;
         }
         run_has_data = true;
         // Each run contributes its last value in a bin: samples come in time order.
         if( current_bin[ c ] != bin && current_bin[ c ] >= 0 ) {
            planner_bins[ c ][ static_cast< std::size_t >( current_bin[ c ] ) ].add( current_value[ c ] );
         }
         current_bin[ c ] = bin;
         current_value[ c ] = values[ c ];
      }
   } );
   flush();
}

std::string report_builder::legend( const problem& p ) const
{
   std::string out = "<div class=\"legend\">";
   for( auto planner : p.planners ) {
      out += "<span class=\"chip\"><span class=\"swatch\" style=\"background:" + std::string( planner_colour( m_db.planners[ planner ].colour ) ) + "\"></span>" + h( m_db.planners[ planner ].label ) + "</span>";
   }
   out += "</div>\n";
   return out;
}

const char* const style_sheet = R"css(
:root { --ink: #1d1d1f; --muted: #666; --line: #ddd; --card: #fff; --page: #f5f6f8; --warn: #B34700; }
* { box-sizing: border-box; }
body { margin: 0; background: var(--page); color: var(--ink); font: 14px/1.45 "DejaVu Sans", "Liberation Sans", Arial, sans-serif; }
main { max-width: 1360px; margin: 0 auto; padding: 20px 24px 40px; }
h1 { font-size: 24px; margin: 4px 0 2px; }
h2 { font-size: 20px; margin: 0 0 6px; }
h3 { font-size: 16px; margin: 22px 0 8px; padding-bottom: 3px; border-bottom: 1px solid var(--line); }
h4 { font-size: 13px; margin: 0 0 4px; font-weight: 600; }
.sub { color: var(--muted); margin: 0 0 10px; }
nav ul { margin: 6px 0 0; padding-left: 20px; columns: 3; }
section.experiment { background: var(--card); border: 1px solid var(--line); border-radius: 8px; padding: 16px 20px 20px; margin: 18px 0; }
.facts { color: var(--muted); margin: 0 0 8px; }
.facts b { color: var(--ink); font-weight: 600; }
.legend { display: flex; flex-wrap: wrap; gap: 6px 14px; margin: 6px 0 4px; }
.chip { display: inline-flex; align-items: center; gap: 6px; }
.swatch { display: inline-block; width: 12px; height: 12px; border-radius: 2px; flex: none; }
.note { color: var(--muted); font-size: 12.5px; margin: 4px 0; }
.warn { color: var(--warn); font-weight: 600; }
table { border-collapse: collapse; font-size: 13px; }
th, td { padding: 4px 10px; border-bottom: 1px solid #eee; text-align: right; vertical-align: top; }
th { background: #fafafa; font-weight: 600; border-bottom: 1px solid var(--line); }
th:first-child, td:first-child { text-align: left; }
td.num { font-variant-numeric: tabular-nums; white-space: nowrap; }
td .q, td .n { display: block; color: var(--muted); font-size: 11.5px; }
td .n.few { color: var(--warn); font-weight: 600; }
.bar { display: inline-block; width: 60px; height: 8px; background: #eee; border-radius: 4px; margin-left: 6px; vertical-align: middle; overflow: hidden; }
.bar > span { display: block; height: 100%; }
.grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(460px, 1fr)); gap: 14px; }
.wide { display: grid; grid-template-columns: repeat(auto-fill, minmax(616px, 1fr)); gap: 14px; }
figure.solve { max-width: 880px; }
figure { margin: 0; background: var(--card); border: 1px solid #eee; border-radius: 6px; padding: 8px 8px 4px; overflow-x: auto; }
figcaption { color: var(--muted); font-size: 12px; margin: 2px 4px 4px; }
svg { display: block; font-family: "DejaVu Sans", "Liberation Sans", Arial, sans-serif; font-size: 12px; }
svg .axis text { fill: #444; font-size: 11px; }
svg .axis-label { fill: #222; font-size: 12px; }
details { margin: 6px 0; }
summary { cursor: pointer; color: #0b5394; }
pre { background: #f7f7f7; border: 1px solid #eee; padding: 8px; font-size: 12px; max-height: 360px; overflow: auto; white-space: pre-wrap; word-break: break-all; }
footer { color: var(--muted); font-size: 12.5px; }
footer li { margin: 3px 0; }
)css";

void report_builder::write_head()
{
   const std::string title = !m_options.title.empty() ? m_options.title : std::filesystem::path( m_db.path ).filename().string();
   m_out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n";
   m_out += "<meta name=\"generator\" content=\"benchlog report\"/>\n<title>" + h( title ) + " – benchmark report</title>\n<style>" + style_sheet + "</style>\n</head>\n<body>\n<main>\n";
   m_out += "<header>\n<h1>Benchmark report: " + h( title ) + "</h1>\n";
   std::size_t runs = 0;
   std::set< std::size_t > planners;
   for( const auto& p : m_problems ) {
      runs += p.runs.size();
      planners.insert( p.planners.begin(), p.planners.end() );
   }
   m_out += "<p class=\"sub\">" + std::to_string( m_problems.size() ) + ( m_problems.size() == 1 ? " experiment" : " experiments" ) + ", " + std::to_string( runs ) + " runs, " + std::to_string( planners.size() ) + " planners";
   if( m_db.progress_rows > 0 ) {
      m_out += ", " + std::to_string( m_db.progress_rows ) + " progress samples";
   }
   m_out += ". Written by <code>benchlog report</code> from the SQLite database; opens offline.</p>\n";
   if( m_problems.size() > 1 ) {
      m_out += "<nav><b>Experiments</b><ul>\n";
      for( std::size_t i = 0; i < m_problems.size(); ++i ) {
         m_out += "<li><a href=\"#experiment-" + std::to_string( i + 1 ) + "\">" + h( m_problems[ i ].name.empty() ? "(no name)" : m_problems[ i ].name ) + "</a> <span class=\"note\">" + std::to_string( m_problems[ i ].runs.size() ) + " runs</span></li>\n";
      }
      m_out += "</ul></nav>\n";
   }
   m_out += "</header>\n";
}

void report_builder::write_problem( std::size_t index, const problem& p )
{
   m_out += "<section class=\"experiment\" id=\"experiment-" + std::to_string( index + 1 ) + "\" data-experiment=\"" + h( p.name ) + "\" data-version=\"" + h( p.shown_version ) + "\">\n";
   m_out += "<h2>Experiment “" + h( p.name.empty() ? "(no name)" : p.name ) + "”</h2>\n";
   // One line of facts; details are in the setup table at the end.
   std::set< std::string > hosts;
   double time_limit = nan;
   double memory_limit = nan;
   const auto host_column = static_cast< std::size_t >( std::find( m_db.experiment_columns.begin(), m_db.experiment_columns.end(), "hostname" ) - m_db.experiment_columns.begin() );
   for( auto e : p.experiments ) {
      const auto& x = m_db.experiments[ e ];
      if( host_column < x.cells.size() && x.cells[ host_column ] ) {
         hosts.insert( *x.cells[ host_column ] );
      }
      if( is_usable( x.time_limit ) ) {
         time_limit = std::isnan( time_limit ) ? x.time_limit : std::max( time_limit, x.time_limit );
      }
      if( is_usable( x.memory_limit ) ) {
         memory_limit = std::isnan( memory_limit ) ? x.memory_limit : std::max( memory_limit, x.memory_limit );
      }
   }
   m_out += "<p class=\"facts\"><b>" + std::to_string( p.shown_runs.size() ) + "</b> runs of <b>" + std::to_string( p.planners.size() ) + "</b> planners · version <b>" + h( version_label( p.shown_version ) ) + "</b>";
   if( p.versions.size() > 1 ) {
      m_out += " (newest of " + std::to_string( p.versions.size() ) + "; " + std::to_string( p.runs.size() - p.shown_runs.size() ) + " runs of older versions appear only in the regression view)";
   }
   if( !hosts.empty() ) {
      m_out += " · host <b>" + h( *hosts.begin() ) + "</b>" + ( hosts.size() > 1 ? " and " + std::to_string( hosts.size() - 1 ) + " more" : "" );
   }
   if( !std::isnan( time_limit ) ) {
      m_out += " · time limit <b>" + format_number( time_limit ) + " s</b>";
   }
   if( !std::isnan( memory_limit ) && memory_limit > 0 ) {
      m_out += " · memory limit <b>" + format_number( memory_limit ) + " MB</b>";
   }
   if( p.experiments.size() > 1 ) {
      m_out += " · " + std::to_string( p.experiments.size() ) + " database experiments with this name, pooled";
   }
   m_out += "</p>\n";
   if( p.shown_runs.empty() ) {
      m_out += "<p class=\"note warn\">This experiment has no runs.</p>\n";
      write_setup( p );
      m_out += "</section>\n";
      return;
   }
   m_out += legend( p );
   write_summary( p );
   write_ecdf( p );
   write_attributes( p );
   write_progress( index, p );
   write_regression( p );
   write_setup( p );
   m_out += "</section>\n";
}

void report_builder::write_summary( const problem& p )
{
   const run_attribute* solved = m_db.solved_attribute ? &m_db.attributes[ *m_db.solved_attribute ] : nullptr;
   const run_attribute* time = m_db.time_attribute ? &m_db.attributes[ *m_db.time_attribute ] : nullptr;
   const run_attribute* length = m_db.find_attribute( "solution_length" );
   const run_attribute* simplified = m_db.find_attribute( "simplified_solution_length" );
   struct column {
      const run_attribute* attribute;
      const char* key;
      std::string header;
   };
   std::vector< column > columns;
   if( time != nullptr ) {
      columns.push_back( { time, "time", attribute_label( time->column ) + " (s)" } );
   }
   if( length != nullptr ) {
      columns.push_back( { length, "length", "solution length" } );
   }
   if( simplified != nullptr ) {
      columns.push_back( { simplified, "simplified", "simplified length" } );
   }
   m_out += "<h3>Summary</h3>\n<table class=\"summary\">\n<thead><tr><th>planner</th><th>runs</th><th>solved</th>";
   for( const auto& c : columns ) {
      m_out += "<th>" + h( c.header ) + "<br/><span class=\"note\">median [Q1, Q3]</span></th>";
   }
   m_out += "</tr></thead>\n<tbody>\n";
   for( auto planner : p.planners ) {
      const auto& runs = p.planner_runs.at( planner );
      const auto& info = m_db.planners[ planner ];
      std::string row_data = " data-planner=\"" + h( info.label ) + "\" data-runs=\"" + std::to_string( runs.size() ) + "\"";
      std::string cells = "<td><span class=\"chip\"><span class=\"swatch\" style=\"background:" + std::string( planner_colour( info.colour ) ) + "\"></span>" + h( info.label ) + "</span></td>";
      cells += "<td class=\"num\">" + std::to_string( runs.size() ) + "</td>";
      if( solved != nullptr ) {
         std::size_t count = 0;
         std::size_t known = 0;
         for( auto r : runs ) {
            const double v = solved->values[ r ];
            known += is_usable( v ) ? 1 : 0;
            count += is_usable( v ) && v != 0 ? 1 : 0;
         }
         const double share = static_cast< double >( count ) / static_cast< double >( runs.size() );
         row_data += " data-solved=\"" + std::to_string( count ) + "\" data-solved-percent=\"" + format_exact( share * 100 ) + "\"";
         cells += "<td class=\"num\">" + format_number( share * 100, 3 ) + "% <span class=\"bar\"><span style=\"width:" + coordinate( share * 100 ) + "%;background:" + planner_colour( info.colour ) + "\"></span></span><span class=\"q\">" + std::to_string( count ) + " of " + std::to_string( runs.size() ) + " runs</span>";
         if( known < runs.size() ) {
            cells += "<span class=\"n few\">" + std::to_string( runs.size() - known ) + " unknown</span>";
         }
         cells += "</td>";
      }
      else {
         cells += "<td class=\"num\">–</td>";
      }
      for( const auto& c : columns ) {
         auto values = usable_values( *c.attribute, runs );
         const box_summary s = summarise( values );
         const std::string key = c.key;
         row_data += " data-" + key + "-n=\"" + std::to_string( s.n ) + "\"";
         if( s.n == 0 ) {
            cells += "<td class=\"num\">–<span class=\"n few\">n=0 of " + std::to_string( runs.size() ) + "</span></td>";
            continue;
         }
         row_data += " data-" + key + "-median=\"" + format_exact( s.median ) + "\" data-" + key + "-q1=\"" + format_exact( s.q1 ) + "\" data-" + key + "-q3=\"" + format_exact( s.q3 ) + "\"";
         const bool few = s.n < runs.size() && ( s.n < 5 || 2 * s.n < runs.size() );
         // Median, then quartiles and n; a statistic from few runs says so in colour.
         cells += "<td class=\"num\">" + format_number( s.median ) + "<span class=\"q\">[" + format_number( s.q1 ) + ", " + format_number( s.q3 ) + "] ";
         if( s.n == runs.size() ) {
            cells += "n=" + std::to_string( s.n ) + "</span></td>";
            continue;
         }
         cells += "</span><span class=\"n" + std::string( few ? " few" : "" ) + "\" title=\"" + std::to_string( runs.size() - s.n ) + " of " + std::to_string( runs.size() ) + " runs have no value\">" + ( few ? "⚠ " : "" ) + "n=" + std::to_string( s.n ) + " of " + std::to_string( runs.size() ) + "</span></td>";
      }
      m_out += "<tr" + row_data + ">" + cells + "</tr>\n";
   }
   m_out += "</tbody>\n</table>\n";
   std::string notes;
   if( solved == nullptr ) {
      notes += "The database has no <code>solved</code> (or <code>success</code>) column: solved rates are unknown. ";
   }
   else if( solved->column != "solved" ) {
      notes += "Solved = the <code>" + h( solved->column ) + "</code> column. ";
   }
   if( solved != nullptr && solved->word_booleans > 0 ) {
      notes += "<code>" + h( solved->column ) + "</code> holds the words true/false (MoveIt 2), read as 1/0. ";
   }
   if( time == nullptr ) {
      notes += "The database has no <code>time</code> column. ";
   }
   notes += "Statistics use the runs with a finite value; <span class=\"warn\">⚠</span> marks a statistic from only some of the runs: fewer than 5, or less than half of them.";
   m_out += "<p class=\"note\">" + notes + "</p>\n";
}

void report_builder::write_ecdf( const problem& p )
{
   if( !m_db.time_attribute ) {
      return;
   }
   const auto& time = m_db.attributes[ *m_db.time_attribute ];
   const run_attribute* solved = m_db.solved_attribute ? &m_db.attributes[ *m_db.solved_attribute ] : nullptr;
   std::vector< line_series > series;
   for( auto planner : p.planners ) {
      const auto& runs = p.planner_runs.at( planner );
      line_series s;
      s.label = m_db.planners[ planner ].label;
      s.colour = m_db.planners[ planner ].colour;
      s.ecdf_total = runs.size();
      for( auto r : runs ) {
         const bool ok = solved == nullptr || ( is_usable( solved->values[ r ] ) && solved->values[ r ] != 0 );
         if( ok && is_usable( time.values[ r ] ) ) {
            s.ecdf_values.push_back( time.values[ r ] );
         }
      }
      std::sort( s.ecdf_values.begin(), s.ecdf_values.end() );
      series.push_back( std::move( s ) );
   }
   double limit = nan;
   for( auto e : p.experiments ) {
      if( m_db.experiments[ e ].version == p.shown_version && is_usable( m_db.experiments[ e ].time_limit ) && m_db.experiments[ e ].time_limit > 0 ) {
         limit = std::isnan( limit ) ? m_db.experiments[ e ].time_limit : std::max( limit, m_db.experiments[ e ].time_limit );
      }
   }
   line_chart_options o;
   o.x_label = attribute_label( time.column ) + " (s)";
   o.y_label = "solved within time";
   o.y_percent = true;
   o.x_allow_log = true;
   o.x_min = nan;
   o.x_max = nan;
   if( !std::isnan( limit ) ) {
      o.x_marker = limit;
      o.x_marker_label = "time limit";
   }
   o.width = 860;
   o.height = 320;
   m_out += "<h3>Time to solve</h3>\n<figure class=\"solve\">" + line_chart( series, o ) + "<figcaption>Empirical distribution of the solve time: the share of " + ( solved != nullptr ? "all runs solved within t seconds. Unsolved runs never count, so a curve ends at the planner's solved rate." : "runs with a time (no solved column: every run is counted as solved)." ) + " Steps are drawn at pixel resolution.</figcaption></figure>\n";
}

void report_builder::write_attributes( const problem& p )
{
   // Order: the attributes people look at first, then the table order, with
   // "simplified X" next to X as in Planner Arena.
   std::vector< std::size_t > order;
   std::vector< bool > placed( m_db.attributes.size(), false );
   const auto place = [ & ]( std::size_t a ) {
      if( placed[ a ] ) {
         return;
      }
      placed[ a ] = true;
      order.push_back( a );
      for( std::size_t b = 0; b < m_db.attributes.size(); ++b ) {
         if( !placed[ b ] && m_db.attributes[ b ].column == "simplified_" + m_db.attributes[ a ].column ) {
            placed[ b ] = true;
            order.push_back( b );
         }
      }
   };
   for( const char* first : { "time", "solved", "success", "status", "memory", "solution_length" } ) {
      for( std::size_t a = 0; a < m_db.attributes.size(); ++a ) {
         if( m_db.attributes[ a ].column == first ) {
            place( a );
         }
      }
   }
   for( std::size_t a = 0; a < m_db.attributes.size(); ++a ) {
      place( a );
   }

   std::string cards;
   std::vector< std::string > unplotted;
   for( auto a : order ) {
      const auto& attribute = m_db.attributes[ a ];
      if( !attribute_selected( attribute.column ) ) {
         continue;
      }
      const std::string label = attribute_label( attribute.column );
      std::size_t usable = 0;
      for( auto r : p.shown_runs ) {
         usable += is_usable( attribute.values[ r ] ) ? 1 : 0;
      }
      if( attribute.kind == attribute_kind::text ) {
         unplotted.push_back( label + " (text)" );
         continue;
      }
      if( usable == 0 && attribute.kind != attribute_kind::enumeration ) {
         unplotted.push_back( label + " (no values here)" );
         continue;
      }
      std::string chart;
      std::vector< std::string > without;  // planners without a value: no row, named in the caption
      if( attribute.kind == attribute_kind::numeric ) {
         std::vector< box_row > rows;
         for( auto planner : p.planners ) {
            const auto& runs = p.planner_runs.at( planner );
            box_row row;
            row.label = m_db.planners[ planner ].label;
            row.colour = m_db.planners[ planner ].colour;
            row.runs = runs.size();
            auto values = usable_values( attribute, runs );
            if( values.empty() ) {
               without.push_back( row.label );
               continue;
            }
            row.summary = summarise( values );
            for( double v : values ) {
               if( v < row.summary.whisker_low || v > row.summary.whisker_high ) {
                  row.outliers.push_back( v );
               }
            }
            rows.push_back( std::move( row ) );
         }
         chart = box_plot( rows, label + unit_suffix( attribute.column ) );
      }
      else if( attribute.kind == attribute_kind::boolean ) {
         std::vector< share_row > rows;
         for( auto planner : p.planners ) {
            const auto& runs = p.planner_runs.at( planner );
            share_row row;
            row.label = m_db.planners[ planner ].label;
            row.colour = m_db.planners[ planner ].colour;
            row.runs = runs.size();
            for( auto r : runs ) {
               const double v = attribute.values[ r ];
               if( is_usable( v ) ) {
                  ++row.values;
                  row.trues += v != 0 ? 1 : 0;
               }
            }
            if( row.values == 0 ) {
               without.push_back( row.label );
               continue;
            }
            rows.push_back( row );
         }
         chart = share_chart( rows );
      }
      else if( attribute.kind == attribute_kind::enumeration ) {
         const auto it = m_db.enums.count( attribute.column ) > 0 ? m_db.enums.find( attribute.column ) : m_db.enums.find( label );
         std::vector< stack_category > categories;
         std::map< std::string, std::size_t > by_description;
         std::map< std::int64_t, std::size_t > by_value;
         for( const auto& v : it->second ) {
            auto [ d, inserted ] = by_description.emplace( v.description, categories.size() );
            if( inserted ) {
               categories.push_back( { v.description, category_colour( v.description, categories.size() ) } );
            }
            by_value.emplace( v.value, d->second );
         }
         const std::size_t enum_categories = categories.size();
         std::vector< stack_row > rows;
         std::map< double, std::size_t > unknown_values;
         std::size_t missing_category = std::numeric_limits< std::size_t >::max();
         for( auto planner : p.planners ) {
            stack_row row;
            row.label = m_db.planners[ planner ].label;
            row.colour = m_db.planners[ planner ].colour;
            for( auto r : p.planner_runs.at( planner ) ) {
               const double v = attribute.values[ r ];
               std::size_t category = 0;
               if( !is_usable( v ) ) {
                  if( missing_category == std::numeric_limits< std::size_t >::max() ) {
                     missing_category = categories.size();
                     categories.push_back( { "no value", "#dddddd" } );
                  }
                  category = missing_category;
               }
               else if( v == std::floor( v ) && std::fabs( v ) < 9e18 && by_value.count( static_cast< std::int64_t >( v ) ) > 0 ) {
                  category = by_value[ static_cast< std::int64_t >( v ) ];
               }
               else {
                  auto [ u, inserted ] = unknown_values.emplace( v, categories.size() );
                  if( inserted ) {
                     categories.push_back( { "value " + format_number( v, 6 ) + " (no description)", category_colour( "", categories.size() - enum_categories + 3 ) } );
                  }
                  category = u->second;
               }
               if( row.counts.size() <= category ) {
                  row.counts.resize( category + 1 );
               }
               ++row.counts[ category ];
            }
            rows.push_back( std::move( row ) );
         }
         // Only the categories that occur, in enum order.
         std::vector< std::size_t > used;
         for( std::size_t c = 0; c < categories.size(); ++c ) {
            if( std::any_of( rows.begin(), rows.end(), [ & ]( const stack_row& row ) { return c < row.counts.size() && row.counts[ c ] > 0; } ) ) {
               used.push_back( c );
            }
         }
         std::vector< stack_category > shown;
         for( auto c : used ) {
            shown.push_back( categories[ c ] );
         }
         for( auto& row : rows ) {
            std::vector< std::size_t > counts;
            for( auto c : used ) {
               counts.push_back( c < row.counts.size() ? row.counts[ c ] : 0 );
            }
            row.counts = std::move( counts );
         }
         chart = stacked_chart( rows, shown );
      }
      else {
         continue;
      }
      // Notes on the whole column (all experiments), so odd data is never silent.
      std::string note;
      const auto add_note = [ & ]( const std::string& text ) { note += ( note.empty() ? "" : "; " ) + text; };
      const auto values = []( std::size_t n, const char* kind ) { return std::to_string( n ) + " " + kind + ( n == 1 ? " value" : " values" ) + " in the column counted as missing"; };
      if( attribute.word_booleans > 0 && attribute.kind == attribute_kind::boolean ) {
         add_note( "true/false words read as 1/0" );
      }
      if( attribute.text_values > 0 ) {
         add_note( values( attribute.text_values, "text" ) );
      }
      if( attribute.nonfinite_values > 0 ) {
         add_note( values( attribute.nonfinite_values, "nan/inf/DBL_MAX" ) );
      }
      if( attribute.kind == attribute_kind::numeric ) {
         double first = nan;
         bool constant = true;
         for( auto r : p.shown_runs ) {
            const double v = attribute.values[ r ];
            if( is_usable( v ) ) {
               constant = constant && ( std::isnan( first ) || v == first );
               first = std::isnan( first ) ? v : first;
            }
         }
         if( constant ) {
            note = "every value is " + format_number( first, 6 ) + ( note.empty() ? "" : "; " + note );
         }
      }
      if( !without.empty() ) {
         std::string list;
         for( const auto& w : without ) {
            list += ( list.empty() ? "" : ", " ) + w;
         }
         note = "no values for " + list + ( note.empty() ? "" : "; " + note );
      }
      cards += "<figure data-attribute=\"" + h( attribute.column ) + "\"><h4>" + h( label ) + h( unit_suffix( attribute.column ) ) + "</h4>" + chart + ( note.empty() ? "" : "<figcaption>" + h( note ) + "</figcaption>" ) + "</figure>\n";
   }
   if( cards.empty() && unplotted.empty() ) {
      return;
   }
   m_out += "<h3>Run attributes</h3>\n<p class=\"note\">Box plots: box = quartiles, black bar = median, ○ = mean, whiskers = most extreme values within 1.5 × IQR, dots = the other values; log scale when positive values span more than three decades. n = runs with a finite value.</p>\n";
   m_out += "<div class=\"grid\">\n" + cards + "</div>\n";
   if( !unplotted.empty() ) {
      std::string list;
      for( const auto& u : unplotted ) {
         list += ( list.empty() ? "" : ", " ) + u;
      }
      m_out += "<p class=\"note\">Not plotted: " + h( list ) + ".</p>\n";
   }
}

void report_builder::write_progress( std::size_t index, const problem& p )
{
   const auto it = m_progress.find( index );
   if( it == m_progress.end() ) {
      return;
   }
   const auto& a = it->second;
   std::string figures;
   for( std::size_t c = 0; c < m_db.progress_columns.size(); ++c ) {
      const auto& column = m_db.progress_columns[ c ];
      if( !attribute_selected( column ) ) {
         continue;
      }
      std::vector< line_series > means;
      std::vector< line_series > counts;
      for( auto planner : p.planners ) {
         const auto bins = a.bins.find( planner );
         if( bins == a.bins.end() ) {
            continue;
         }
         const auto& b = bins->second[ c ];
         line_series mean;
         line_series count;
         mean.label = count.label = m_db.planners[ planner ].label;
         mean.colour = count.colour = m_db.planners[ planner ].colour;
         bool any = false;
         for( std::size_t k = 0; k < b.size(); ++k ) {
            const mean_interval m = b[ k ].interval();
            const double centre = a.bin_width * static_cast< double >( k );
            const double x0 = std::max( 0.0, centre - a.bin_width / 2 );
            any = any || m.n > 0;
            mean.points.push_back( { centre, m.n > 0 ? m.mean : nan } );
            mean.band_low.push_back( m.n > 1 ? m.mean - m.half_width : nan );
            mean.band_high.push_back( m.n > 1 ? m.mean + m.half_width : nan );
            count.points.push_back( { x0, static_cast< double >( m.n ) } );
            count.points.push_back( { centre + a.bin_width / 2, static_cast< double >( m.n ) } );
         }
         if( any ) {
            means.push_back( std::move( mean ) );
            counts.push_back( std::move( count ) );
         }
      }
      if( means.empty() ) {
         continue;
      }
      const std::string label = attribute_label( column ) + unit_suffix( column );
      line_chart_options o;
      o.x_label = "time (s)";
      o.y_label = "mean " + attribute_label( column );
      o.x_min = 0;
      o.x_max = a.bin_width * ( static_cast< double >( a.bin_count ) - 0.5 );
      o.height = 280;
      line_chart_options oc = o;
      oc.y_label = "runs with data";
      oc.y_from_zero = true;
      oc.height = 200;
      figures += "<figure data-progress=\"" + h( column ) + "\"><h4>" + h( label ) + " over time</h4>" + line_chart( means, o ) + line_chart( counts, oc ) + "</figure>\n";
   }
   if( figures.empty() ) {
      return;
   }
   m_out += "<h3>Progress</h3>\n<p class=\"note\">Time is cut into " + std::to_string( a.bin_count ) + " bins of " + format_number( a.bin_width ) + " s (about the sampling period) centred on multiples of it. In each bin, each run contributes its last finite sample; the line is the mean over those runs and the band its 95% confidence interval (Student t with n − 1 degrees of freedom; no band where n &lt; 2). Below each chart: the number of runs with data in each bin — a mean from few runs is not a trend.</p>\n";
   std::string with_data;
   for( auto planner : p.planners ) {
      const auto n = a.runs_with_data.find( planner );
      with_data += ( with_data.empty() ? "" : ", " ) + m_db.planners[ planner ].label + " " + std::to_string( n == a.runs_with_data.end() ? 0 : n->second ) + "/" + std::to_string( p.planner_runs.at( planner ).size() );
   }
   m_out += "<p class=\"note\">Runs with progress data: " + h( with_data ) + ".</p>\n<div class=\"wide\">\n" + figures + "</div>\n";
}

void report_builder::write_regression( const problem& p )
{
   std::vector< std::string > versions;
   for( const auto& v : p.versions ) {
      const bool has_runs = std::any_of( p.runs.begin(), p.runs.end(), [ & ]( std::size_t r ) { return m_db.experiments[ m_db.run_experiment[ r ] ].version == v; } );
      if( has_runs ) {
         versions.push_back( v );
      }
   }
   if( versions.size() < 2 ) {
      return;
   }
   std::vector< std::size_t > attributes;
   if( m_selected_attributes.empty() ) {
      for( const char* name : { "time", "solved", "success", "solution_length", "simplified_solution_length", "memory" } ) {
         for( std::size_t a = 0; a < m_db.attributes.size(); ++a ) {
            if( m_db.attributes[ a ].column == name ) {
               attributes.push_back( a );
            }
         }
      }
   }
   else {
      for( std::size_t a = 0; a < m_db.attributes.size(); ++a ) {
         if( attribute_selected( m_db.attributes[ a ].column ) ) {
            attributes.push_back( a );
         }
      }
   }
   // Planners of any version, in the global order.
   std::map< std::size_t, std::map< std::string, std::vector< std::size_t > > > runs_by;  // planner -> version -> runs
   for( auto r : p.runs ) {
      runs_by[ m_db.run_planner[ r ] ][ m_db.experiments[ m_db.run_experiment[ r ] ].version ].push_back( r );
   }
   std::vector< bar_series > series;
   std::vector< std::size_t > series_planner;
   for( const auto& entry : runs_by ) {
      series.push_back( { m_db.planners[ entry.first ].label, m_db.planners[ entry.first ].colour } );
      series_planner.push_back( entry.first );
   }
   std::string figures;
   for( auto a : attributes ) {
      const auto& attribute = m_db.attributes[ a ];
      if( attribute.kind != attribute_kind::numeric && attribute.kind != attribute_kind::boolean ) {
         continue;
      }
      std::vector< bar_group > groups;
      for( const auto& v : versions ) {
         bar_group g;
         g.label = version_label( v );
         for( std::size_t s = 0; s < series.size(); ++s ) {
            const auto& by_version = runs_by[ series_planner[ s ] ];
            const auto runs = by_version.find( v );
            if( runs == by_version.end() ) {
               continue;
            }
            g.bars.push_back( { s, mean_with_interval( usable_values( attribute, runs->second ) ) } );
         }
         groups.push_back( std::move( g ) );
      }
      const bool percent = attribute.kind == attribute_kind::boolean;
      const std::string label = attribute_label( attribute.column ) + unit_suffix( attribute.column );
      figures += "<figure data-regression=\"" + h( attribute.column ) + "\"><h4>" + h( label ) + " by version</h4>" + grouped_bar_chart( groups, series, "mean " + label, percent ) + "</figure>\n";
   }
   if( figures.empty() ) {
      return;
   }
   m_out += "<h3>Regression across versions</h3>\n<p class=\"note\">Mean per planner and version with 95% confidence intervals (Student t); all runs of every version of this experiment.</p>\n<div class=\"wide\">\n" + figures + "</div>\n";
}

// lscpu's model name (or vendor and architecture) and CPU count; else the first line.
std::string cpu_summary( const std::string& cpuinfo )
{
   std::map< std::string, std::string > fields;
   std::string first;
   std::size_t start = 0;
   while( start < cpuinfo.size() ) {
      const std::size_t end = std::min( cpuinfo.find( '\n', start ), cpuinfo.size() );
      std::string line = cpuinfo.substr( start, end - start );
      start = end + 1;
      line.erase( 0, std::min( line.find_first_not_of( " \t" ), line.size() ) );
      if( first.empty() && !line.empty() ) {
         first = line;
      }
      const std::size_t colon = line.find( ':' );
      if( colon == std::string::npos ) {
         continue;
      }
      const std::size_t value = line.find_first_not_of( " \t", colon + 1 );
      if( value != std::string::npos ) {
         fields.emplace( line.substr( 0, colon ), line.substr( value ) );
      }
   }
   std::string out;
   if( fields.count( "Model name" ) > 0 ) {
      out = fields[ "Model name" ];
   }
   else if( fields.count( "machdep.cpu.brand_string" ) > 0 ) {
      out = fields[ "machdep.cpu.brand_string" ];
   }
   else if( fields.count( "Vendor ID" ) > 0 || fields.count( "Architecture" ) > 0 ) {
      out = fields[ "Vendor ID" ] + ( fields.count( "Vendor ID" ) > 0 && fields.count( "Architecture" ) > 0 ? " " : "" ) + fields[ "Architecture" ];
   }
   else {
      return first;
   }
   if( fields.count( "CPU(s)" ) > 0 ) {
      out += ", " + fields[ "CPU(s)" ] + " CPUs";
   }
   return out;
}

std::string block( const std::string& text )
{
   if( text.size() <= max_block_chars ) {
      return "<pre>" + h( text ) + "</pre>";
   }
   return "<pre>" + h( text.substr( 0, max_block_chars ) ) + "</pre><p class=\"note\">(first " + std::to_string( max_block_chars ) + " of " + std::to_string( text.size() ) + " bytes)</p>";
}

void report_builder::write_setup( const problem& p )
{
   const auto& columns = m_db.experiment_columns;
   const auto column_index = [ & ]( const std::string& name ) -> std::ptrdiff_t {
      const auto it = std::find( columns.begin(), columns.end(), name );
      return it == columns.end() ? -1 : it - columns.begin();
   };
   struct shown_column {
      std::string header;
      std::ptrdiff_t index;
   };
   std::vector< shown_column > shown;
   for( const auto& [ name, header ] : std::vector< std::pair< std::string, std::string > >{ { "id", "id" }, { "version", "version" }, { "hostname", "host" }, { "date", "date" }, { "timelimit", "time limit (s)" }, { "memorylimit", "memory limit (MB)" }, { "runcount", "runs per planner" }, { "totaltime", "total time (s)" }, { "seed", "seed" } } ) {
      const auto i = column_index( name );
      if( i >= 0 ) {
         shown.push_back( { header, i } );
      }
   }
   for( const auto& parameter : m_db.parameter_columns ) {
      shown.push_back( { attribute_label( parameter ), column_index( parameter ) } );
   }
   const auto cpu = column_index( "cpuinfo" );
   const auto setup = column_index( "setup" );
   m_out += "<h3>Setup</h3>\n";
   if( !m_db.parameter_columns.empty() ) {
      m_out += "<p class=\"note\">Experiment parameters: the columns after the 12 fixed ones (" + h( [ & ] {
         std::string list;
         for( const auto& c : m_db.parameter_columns ) {
            list += ( list.empty() ? "" : ", " ) + attribute_label( c );
         }
         return list;
      }() ) + ").</p>\n";
   }
   m_out += "<div style=\"overflow-x:auto\"><table class=\"setup\">\n<thead><tr>";
   for( const auto& c : shown ) {
      m_out += "<th>" + h( c.header ) + "</th>";
   }
   m_out += cpu >= 0 ? "<th>CPU</th>" : "";
   m_out += "</tr></thead>\n<tbody>\n";
   for( auto e : p.experiments ) {
      const auto& x = m_db.experiments[ e ];
      m_out += "<tr>";
      for( const auto& c : shown ) {
         const auto& cell = x.cells[ static_cast< std::size_t >( c.index ) ];
         m_out += "<td>" + ( cell ? h( truncate( *cell, 200 ) ) : std::string( "<span class=\"note\">NULL</span>" ) ) + "</td>";
      }
      if( cpu >= 0 ) {
         const auto& cell = x.cells[ static_cast< std::size_t >( cpu ) ];
         m_out += "<td>" + ( cell ? h( truncate( cpu_summary( *cell ), 80 ) ) : std::string( "<span class=\"note\">NULL</span>" ) ) + "</td>";
      }
      m_out += "</tr>\n";
   }
   m_out += "</tbody>\n</table></div>\n";
   // Long texts collapsed; identical ones shown once.
   std::set< std::string > seen;
   for( auto e : p.experiments ) {
      const auto& x = m_db.experiments[ e ];
      for( const auto& [ index, what ] : { std::pair( cpu, "CPU information" ), std::pair( setup, "planning setup" ) } ) {
         if( index < 0 || !x.cells[ static_cast< std::size_t >( index ) ] || x.cells[ static_cast< std::size_t >( index ) ]->empty() ) {
            continue;
         }
         const auto& text = *x.cells[ static_cast< std::size_t >( index ) ];
         if( !seen.insert( std::string( what ) + '\n' + text ).second ) {
            continue;
         }
         m_out += "<details><summary>" + std::string( what ) + ( p.experiments.size() > 1 ? " (experiment " + std::to_string( x.id ) + ")" : "" ) + "</summary>" + block( text ) + "</details>\n";
      }
   }
   std::string settings;
   for( auto planner : p.planners ) {
      const auto& info = m_db.planners[ planner ];
      for( const auto& s : info.settings ) {
         // The reference reader stores "name = value\n;" per parameter.
         std::string text;
         for( std::size_t i = 0; i < s.size(); ++i ) {
            if( s[ i ] == '\n' && i + 1 < s.size() && s[ i + 1 ] == ';' ) {
               text += '\n';
               ++i;
               continue;
            }
            text += s[ i ];
         }
         settings += "<h4>" + h( info.label ) + "</h4>" + block( text );
      }
   }
   if( !settings.empty() ) {
      m_out += "<details><summary>planner settings</summary>" + settings + "</details>\n";
   }
}

void report_builder::write_notes()
{
   m_out += "<footer>\n<h3>How to read this report</h3>\n<ul>\n";
   m_out += "<li>Experiments with the same name are one problem, and planners are grouped by name without the <code>geometric_</code>/<code>control_</code> prefix, as in Planner Arena. Each planner keeps its colour in every plot (Okabe–Ito and Paul Tol colour-blind-safe palettes).</li>\n";
   m_out += "<li>When an experiment holds several versions, the summary and plots show the newest version (digit-aware order) and the regression view compares all of them.</li>\n";
   m_out += "<li>Quartiles and medians interpolate linearly between order statistics (type 7, as R and numpy). Missing values — NULL, text, nan, inf and the 1.8e308 stand-in of MoveIt and robowflex — are left out and counted: n is the number of runs with a value.</li>\n";
   m_out += "<li>Hover over a plot element for its numbers.</li>\n";
   std::vector< std::string > idle;
   for( const auto& planner : m_db.planners ) {
      if( planner.runs == 0 ) {
         idle.push_back( planner.label );
      }
   }
   if( !idle.empty() ) {
      std::string list;
      for( const auto& i : idle ) {
         list += ( list.empty() ? "" : ", " ) + i;
      }
      m_out += "<li class=\"warn\">Planners without runs in the database: " + h( list ) + ".</li>\n";
   }
   if( m_db.orphan_runs > 0 ) {
      m_out += "<li class=\"warn\">" + std::to_string( m_db.orphan_runs ) + " runs refer to a missing experiment or planner and are left out.</li>\n";
   }
   if( !m_db.has_progress_table ) {
      m_out += "<li>The database has no progress table.</li>\n";
   }
   m_out += "</ul>\n</footer>\n";
}

std::string report_builder::build()
{
   make_problems();
   resolve_attributes();
   aggregate_progress();
   write_head();
   if( m_problems.empty() ) {
      m_out += "<p class=\"note warn\">The database holds no experiments.</p>\n";
   }
   for( std::size_t i = 0; i < m_problems.size(); ++i ) {
      write_problem( i, m_problems[ i ] );
   }
   write_notes();
   m_out += "</main>\n</body>\n</html>\n";
   return std::move( m_out );
}

}  // namespace

void write_report( const std::string& db_path, std::ostream& html, const report_options& options )
{
   const database db( db_path );
   report_builder builder( db, options );
   const std::string page = builder.build();
   html.write( page.data(), static_cast< std::streamsize >( page.size() ) );
   if( !html ) {
      throw report_error( report_error::kind::io, "cannot write the report" );
   }
}

}  // namespace benchlog::report
