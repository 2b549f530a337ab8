#include "builder.hpp"

#include <filesystem>
#include <ostream>

#include "identity.hpp"
#include "svg.hpp"
#include "text.hpp"

namespace benchlog::report::detail {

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
   // Experiments that share a name but not their time limit, memory limit, host or
   // parameters are apart, labelled (identity.hpp); versions stay together (the
   // newest is shown, the regression view compares them); a facet's column is the
   // panels' and not part of the label.
   std::set< std::string > excluded{ "version" };
   if( !m_options.facet.empty() ) {
      excluded.insert( m_options.facet );
   }
   const auto labels = experiment_labels( { { &m_db, std::vector< bool >( m_db.experiments.size(), true ) } }, excluded, m_options.pool ).front();
   std::map< std::string, std::size_t > by_name;
   std::map< std::string, std::size_t > by_label;
   std::vector< std::size_t > problem_of_experiment( m_db.experiments.size() );
   for( std::size_t e = 0; e < m_db.experiments.size(); ++e ) {
      const auto& name = m_db.experiments[ e ].name;
      by_name.emplace( name, 0 );
      auto [ it, inserted ] = by_label.emplace( labels[ e ], m_problems.size() );
      if( inserted ) {
         m_problems.push_back( problem{} );
         m_problems.back().name = labels[ e ];
         m_problems.back().experiment_name = name;
      }
      m_problems[ it->second ].experiments.push_back( e );
      problem_of_experiment[ e ] = it->second;
   }
   if( !m_options.experiments.empty() ) {
      for( const auto& wanted : m_options.experiments ) {
         if( by_name.count( wanted ) == 0 ) {
            std::string known;
            for( const auto& [ n, unused ] : by_name ) {
               known += ( known.empty() ? "" : ", " ) + ( "'" + n + "'" );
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
         if( std::find( m_options.experiments.begin(), m_options.experiments.end(), p.experiment_name ) != m_options.experiments.end() ) {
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


std::string report_builder::downloads( const std::string& experiment, const std::string& attribute, const std::string& plot, const std::string& title, const chart& c ) const
{
   return m_options.downloads ? download_links( experiment, attribute, plot, title, c.svg, c.csv ) : std::string();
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


namespace {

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
.verdict { font-weight: 600; padding: 6px 10px; border-radius: 6px; display: inline-block; }
.verdict.bad { background: #fde7e1; color: #9c2a00; }
.verdict.ok { background: #e3f4ea; color: #1d6b3a; }
table.compare { width: 100%; table-layout: fixed; }
table.compare td, table.compare td.num { white-space: normal; overflow-wrap: anywhere; }
table.compare col.attribute { width: 15%; } table.compare col.n { width: 7%; } table.compare col.value { width: 15%; }
table.compare col.change { width: 18%; } table.compare col.p { width: 11%; } table.compare col.verdict { width: 19%; }
table.compare tr.bad td:last-child { color: #9c2a00; font-weight: 600; }
table.compare tr.good td:last-child { color: #1d6b3a; font-weight: 600; }
table.compare tr.few td:last-child { color: var(--warn); }
.scroll { overflow-x: auto; }
figure { margin: 0; background: var(--card); border: 1px solid #eee; border-radius: 6px; padding: 8px 8px 4px; overflow-x: auto; }
figcaption { color: var(--muted); font-size: 12px; margin: 2px 4px 4px; }
svg { display: block; font-family: "DejaVu Sans", "Liberation Sans", Arial, sans-serif; font-size: 12px; }
p.downloads { margin: 2px 4px 0; font-size: 12px; }
p.downloads a { color: #0b5394; margin-right: 10px; }
details { margin: 6px 0; }
summary { cursor: pointer; color: #0b5394; }
pre { background: #f7f7f7; border: 1px solid #eee; padding: 8px; font-size: 12px; max-height: 360px; overflow: auto; white-space: pre-wrap; word-break: break-all; }
footer { color: var(--muted); font-size: 12.5px; }
footer li { margin: 3px 0; }
)css";


}  // namespace

void report_builder::write_head()
{
   const std::string title = !m_options.title.empty() ? m_options.title : std::filesystem::path( m_db.path ).filename().string();
   m_out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n";
   m_out += "<meta name=\"generator\" content=\"benchlog report\"/>\n<title>" + h( title ) + " – benchmark report</title>\n<style>" + style_sheet + svg_style + "</style>\n</head>\n<body>\n<main>\n";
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
   // The ids of the experiments rows the section stands for, so that a reader (and the
   // tests) can tell experiments that share a name apart.
   std::string ids;
   for( auto e : p.experiments ) {
      ids += ( ids.empty() ? "" : "," ) + std::to_string( m_db.experiments[ e ].id );
   }
   m_out += "<section class=\"experiment\" id=\"experiment-" + std::to_string( index + 1 ) + "\" data-experiment=\"" + h( p.name ) + "\" data-version=\"" + h( p.shown_version ) + "\" data-experiment-ids=\"" + ids + "\">\n";
   m_out += "<h2>Experiment “" + h( p.name.empty() ? "(no name)" : p.name ) + "”</h2>\n";
   // One line of facts; details are in the setup table at the end.
   std::set< std::string > hosts;
   double time_limit = nan;
   double shortest_limit = nan;
   double memory_limit = nan;
   const auto host_column = static_cast< std::size_t >( std::find( m_db.experiment_columns.begin(), m_db.experiment_columns.end(), "hostname" ) - m_db.experiment_columns.begin() );
   for( auto e : p.experiments ) {
      const auto& x = m_db.experiments[ e ];
      if( host_column < x.cells.size() && x.cells[ host_column ] ) {
         hosts.insert( *x.cells[ host_column ] );
      }
      if( is_usable( x.time_limit ) ) {
         shortest_limit = std::isnan( shortest_limit ) ? x.time_limit : std::min( shortest_limit, x.time_limit );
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
      m_out += " · time limit <b>" + ( shortest_limit < time_limit ? format_number( shortest_limit ) + "–" : std::string() ) + format_number( time_limit ) + " s</b>";
   }
   if( !std::isnan( memory_limit ) && memory_limit > 0 ) {
      m_out += " · memory limit <b>" + format_number( memory_limit ) + " MB</b>";
   }
   if( p.experiments.size() > 1 ) {
      const auto fields = differing_fields( m_db, p.experiments, { "version" } );
      std::string list;
      for( const auto& f : fields ) {
         list += ( list.empty() ? "" : ", " ) + f;
      }
      m_out += " · " + std::to_string( p.experiments.size() ) + " database experiments with this name" + ( fields.empty() ? std::string( "" ) : ( m_options.pool ? ", pooled (--pool) across " : ", by " ) + h( list ) );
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
   write_facets( p );
   write_attributes( p );
   write_progress( index, p );
   write_regression( p );
   write_setup( p );
   m_out += "</section>\n";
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
   write_comparison();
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


}  // namespace benchlog::report::detail

namespace benchlog::report {

void write_report( const std::string& db_path, std::ostream& html, const report_options& options )
{
   const detail::database db( db_path );
   detail::report_builder builder( db, options );
   const std::string page = builder.build();
   html.write( page.data(), static_cast< std::streamsize >( page.size() ) );
   if( !html ) {
      throw report_error( report_error::kind::io, "cannot write the report" );
   }
}

}  // namespace benchlog::report
