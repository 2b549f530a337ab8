// benchlog compare's section (the tests of spec/compare.md, with the two solve-time
// distributions overlaid) and the solve time in one panel per value of a benchmark
// parameter (Planner Arena's "all (separate)").
#include "builder.hpp"

#include "benchlog/compare.hpp"
#include "identity.hpp"
#include "text.hpp"

namespace benchlog::report::detail {

namespace {

std::string selection_label( const std::vector< std::pair< std::string, std::string > >& where, const std::string& planner )
{
   std::string label;
   for( const auto& [ column, value ] : where ) {
      label += ( label.empty() ? "" : ", " ) + column + "=" + value;
   }
   if( !planner.empty() ) {
      label += ( label.empty() ? "" : ": " ) + planner;
   }
   return label.empty() ? std::string( "all runs" ) : label;
}

line_series ecdf( const std::string& label, std::size_t colour, const std::vector< compare::observation >& runs )
{
   line_series s;
   s.label = label;
   s.colour = colour;
   s.ecdf_total = runs.size();
   for( const auto& o : runs ) {
      if( o.event ) {
         s.ecdf_values.push_back( o.time );
      }
   }
   std::sort( s.ecdf_values.begin(), s.ecdf_values.end() );
   return s;
}

line_chart_options solve_time_chart( double width, double height, double limit )
{
   line_chart_options options;
   options.x_label = "time (s)";
   options.x_column = "time";
   options.y_label = "solved within time";
   options.y_percent = true;
   options.x_allow_log = true;
   options.x_min = nan;
   options.x_max = nan;
   if( limit > 0 ) {
      options.x_marker = limit;
      options.x_marker_label = "time limit";
   }
   options.width = width;
   options.height = height;
   return options;
}

}  // namespace

void report_builder::write_comparison()
{
   if( m_options.baseline.empty() && m_options.candidate.empty() && m_options.planners.first.empty() ) {
      return;
   }
   compare::input baseline{ m_db.path, { m_options.baseline }, selection_label( m_options.baseline, m_options.planners.first ) };
   compare::input candidate{ m_db.path, { m_options.candidate }, selection_label( m_options.candidate, m_options.planners.second ) };
   compare::options o;
   o.planner_pair = m_options.planners;
   o.pool = m_options.pool;
   o.experiments = m_options.experiments;
   // --attribute limits the comparison too; success and time are always compared.
   if( !m_options.attributes.empty() ) {
      if( m_db.solved_attribute ) {
         o.attributes.push_back( "solved" );
      }
      if( m_db.time_attribute ) {
         o.attributes.push_back( "time" );
      }
      for( const auto& a : m_options.attributes ) {
         if( m_db.find_attribute( normalised( a ) ) != nullptr ) {   // progress columns are not compared
            o.attributes.push_back( normalised( a ) );
         }
      }
   }
   compare::result r;
   try {
      r = compare::compare( baseline, candidate, o );
   }
   catch( const compare::compare_error& e ) {
      const auto k = e.error_kind();
      throw report_error( k == compare::compare_error::kind::io ? report_error::kind::io : k == compare::compare_error::kind::usage ? report_error::kind::usage : report_error::kind::invalid, e.what() );
   }
   const bool nothing = !r.nothing_compared.empty();
   m_out += "<section class=\"experiment comparison\" id=\"comparison\" data-verdict=\"" + std::string( r.regression() ? "regression" : nothing ? "nothing tested" : "no regression" ) + "\">\n";
   m_out += "<h2>Comparison: " + h( r.baseline_label ) + " → " + h( r.candidate_label ) + "</h2>\n";
   m_out += "<p class=\"verdict " + std::string( r.regression() || nothing ? "bad" : "ok" ) + "\">" + h( compare::summary_text( r ) ) + "</p>\n";
   if( nothing ) {
      m_out += "<p class=\"note warn\">Nothing tested: " + h( r.nothing_compared ) + "</p>\n";
   }
   for( const auto& w : r.warnings ) {
      m_out += "<p class=\"note warn\">Warning: " + h( w ) + "</p>\n";
   }
   m_out += "<p class=\"note\">Rates: Wilson intervals, Newcombe's difference, Fisher's exact test. Time to solve, censored at the time limit: Kaplan–Meier medians (Brookmeyer–Crowley intervals), log-rank test, Peto hazard ratio. Other attributes: medians, Hodges–Lehmann shift, Cliff's delta, Mann–Whitney U. Holm's correction over the tests; a regression is significant, in the bad direction and beyond the threshold (time 10 %, rates 5 pt, others 10 %). Same as <code>benchlog compare</code> (spec/compare.md).</p>\n";
   const auto& header = compare::table_header();
   for( const auto& g : r.groups ) {
      m_out += "<h3>" + h( compare::group_title( g ) ) + " <span class=\"note\">" + std::to_string( g.baseline_runs ) + " vs " + std::to_string( g.candidate_runs ) + " runs</span></h3>\n";
      for( const auto& n : g.notes ) {
         m_out += "<p class=\"note warn\">" + h( n ) + "</p>\n";
      }
      // Fixed column widths: the table fits its section (1280 px and less), cells wrap.
      m_out += "<div class=\"scroll\"><table class=\"compare\"><colgroup><col class=\"attribute\"/><col class=\"n\"/><col class=\"value\"/><col class=\"value\"/><col class=\"change\"/><col class=\"p\"/><col class=\"verdict\"/></colgroup><thead><tr>";
      for( const auto& c : header ) {
         m_out += "<th>" + h( c ) + "</th>";
      }
      m_out += "</tr></thead><tbody>\n";
      const auto rows = compare::table_cells( g, o.power );
      for( std::size_t i = 0; i < rows.size(); ++i ) {
         const auto v = g.attributes[ i ].outcome;
         const char* cls = v == compare::verdict::regression ? " class=\"bad\"" : v == compare::verdict::improvement ? " class=\"good\"" : v == compare::verdict::not_enough_runs ? " class=\"few\"" : "";
         m_out += std::string( "<tr" ) + cls + " data-attribute=\"" + h( g.attributes[ i ].attribute ) + "\" data-verdict=\"" + compare::verdict_name( v ) + "\">";
         for( std::size_t c = 0; c < rows[ i ].size(); ++c ) {
            m_out += ( c == 0 || c + 1 == rows[ i ].size() ? "<td>" : "<td class=\"num\">" ) + h( rows[ i ][ c ] ) + "</td>";
         }
         m_out += "</tr>\n";
      }
      m_out += "</tbody></table></div>\n";
      if( !g.baseline_times.empty() || !g.candidate_times.empty() ) {
         std::vector< line_series > series{ ecdf( r.baseline_label, 0, g.baseline_times ), ecdf( r.candidate_label, 1, g.candidate_times ) };
         const chart c = line_chart( series, solve_time_chart( 860, 300, g.time_limit ) );
         m_out += "<figure class=\"solve\"><div class=\"legend\"><span class=\"chip\"><span class=\"swatch\" style=\"background:" + std::string( planner_colour( 0 ) ) + "\"></span>baseline: " + h( r.baseline_label ) +
                  "</span><span class=\"chip\"><span class=\"swatch\" style=\"background:" + planner_colour( 1 ) + "\"></span>candidate: " + h( r.candidate_label ) + "</span></div>" + c.svg +
                  downloads( compare::group_title( g ), "time", "comparison", compare::group_title( g ) + ": " + r.baseline_label + " vs " + r.candidate_label, c ) +
                  "<figcaption>The share of all runs solved within t seconds, baseline and candidate overlaid; unsolved runs are censored at the time limit and never count.</figcaption></figure>\n";
      }
   }
   if( !r.unmatched.empty() ) {
      m_out += "<p class=\"note\">Not compared: ";
      for( std::size_t i = 0; i < r.unmatched.size(); ++i ) {
         m_out += ( i ? "; " : "" ) + h( r.unmatched[ i ] );
      }
      m_out += "</p>\n";
   }
   m_out += "</section>\n";
}

void report_builder::write_facets( const problem& p )
{
   if( m_options.facet.empty() || !m_db.time_attribute ) {
      return;
   }
   // An experiments column (a benchmark parameter), or else a planner parameter
   // (benchlog-produce's -p 'RRT:range=0.1|0.2' sweep): the value of each run.
   const auto column = std::find( m_db.experiment_columns.begin(), m_db.experiment_columns.end(), m_options.facet );
   std::map< std::size_t, std::string > planner_value;   // planner index -> its value of the parameter
   if( column == m_db.experiment_columns.end() ) {
      std::set< std::string > parameters;
      for( std::size_t i = 0; i < m_db.planners.size(); ++i ) {
         std::string value;
         for( const auto& text : m_db.planners[ i ].settings ) {
            const auto settings = planner_settings( text );
            for( const auto& [ key, v ] : settings ) {
               parameters.insert( key );
            }
            if( const auto it = settings.find( m_options.facet ); it != settings.end() && value.find( it->second ) == std::string::npos ) {
               value += ( value.empty() ? "" : "|" ) + it->second;
            }
         }
         if( !value.empty() ) {
            planner_value[ i ] = value;
         }
      }
      if( planner_value.empty() ) {
         std::string known;
         for( const auto& c : m_db.experiment_columns ) {
            known += ( known.empty() ? "" : ", " ) + c;
         }
         for( const auto& name : parameters ) {
            known += ", " + name + " (planner)";
         }
         throw report_error( report_error::kind::invalid, m_db.path + ": no experiments column or planner parameter '" + m_options.facet + "' to draw panels by (" + known + ")" );
      }
   }
   const auto c = static_cast< std::size_t >( column - m_db.experiment_columns.begin() );
   const auto value_of_run = [ & ]( std::size_t planner, std::size_t r ) -> std::string {
      if( column == m_db.experiment_columns.end() ) {
         const auto it = planner_value.find( planner );
         return it == planner_value.end() ? std::string( "(none)" ) : it->second;
      }
      const auto& cell = m_db.experiments[ m_db.run_experiment[ r ] ].cells[ c ];
      return cell ? *cell : std::string( "(none)" );
   };
   const auto& time = m_db.attributes[ *m_db.time_attribute ];
   const run_attribute* solved = m_db.solved_attribute ? &m_db.attributes[ *m_db.solved_attribute ] : nullptr;
   // value -> planner -> runs, over the shown version's runs.
   std::map< std::string, std::map< std::size_t, std::vector< compare::observation > > > panels;
   for( const auto& [ planner, runs ] : p.planner_runs ) {
      for( auto r : runs ) {
         const bool ok = solved == nullptr || ( is_usable( solved->values[ r ] ) && solved->values[ r ] != 0 );
         auto& v = panels[ value_of_run( planner, r ) ][ planner ];
         v.push_back( { is_usable( time.values[ r ] ) ? time.values[ r ] : 0.0, ok && is_usable( time.values[ r ] ) } );
      }
   }
   std::vector< std::string > values;
   for( const auto& [ value, planners ] : panels ) {
      values.push_back( value );
   }
   std::sort( values.begin(), values.end(), version_less );
   m_out += "<h3>Time to solve by " + h( m_options.facet ) + "</h3>\n<div class=\"grid facets\" data-facet=\"" + h( m_options.facet ) + "\">\n";
   for( const auto& value : values ) {
      std::vector< line_series > series;
      std::string caption;
      std::size_t runs = 0;
      for( auto planner : p.planners ) {
         const auto it = panels[ value ].find( planner );
         if( it == panels[ value ].end() ) {
            continue;
         }
         series.push_back( ecdf( m_db.planners[ planner ].label, m_db.planners[ planner ].colour, it->second ) );
         runs += it->second.size();
         const auto& s = series.back();
         caption += ( caption.empty() ? "" : ", " ) + m_db.planners[ planner ].label + " " + format_number( s.ecdf_total > 0 ? 100.0 * static_cast< double >( s.ecdf_values.size() ) / static_cast< double >( s.ecdf_total ) : 0, 3 ) + "%";
      }
      const chart panel = line_chart( series, solve_time_chart( 440, 240, 0 ) );
      m_out += "<figure data-value=\"" + h( value ) + "\"><h4>" + h( m_options.facet ) + " = " + h( value ) + "</h4>" + panel.svg +
               downloads( p.name, "time", m_options.facet + "=" + value, p.name + ": time to solve, " + m_options.facet + " = " + value, panel ) + "<figcaption>" + std::to_string( runs ) + " runs; solved: " + h( caption ) +
               "</figcaption></figure>\n";
   }
   m_out += "</div>\n";
}

}  // namespace benchlog::report::detail
