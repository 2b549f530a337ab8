// Progress over time (aggregated while the table streams) and the regression
// view across versions.
#include "builder.hpp"

#include "svg.hpp"
#include "text.hpp"

namespace benchlog::report::detail {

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
      std::string csv = csv_row( { "planner", "time from", "time to", "runs", "mean " + column, "95% CI low", "95% CI high" } );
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
            if( m.n > 0 ) {
               csv += csv_row( { mean.label, csv_number( x0 ), csv_number( centre + a.bin_width / 2 ), std::to_string( m.n ), csv_number( m.mean ), m.n > 1 ? csv_number( m.mean - m.half_width ) : "", m.n > 1 ? csv_number( m.mean + m.half_width ) : "" } );
            }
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
      const chart mean_chart = line_chart( means, o );
      const chart count_chart = line_chart( counts, oc );
      figures += "<figure data-progress=\"" + h( column ) + "\"><h4>" + h( label ) + " over time</h4>" + mean_chart.svg + count_chart.svg +
                 downloads( p.name, column, "progress", p.name + ": " + label + " over time", { stack_svgs( { mean_chart.svg, count_chart.svg } ), csv } ) + "</figure>\n";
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
   std::vector< std::size_t > shown;
   if( m_selected_attributes.empty() ) {
      for( const char* name : { "time", "solved", "success", "solution_length", "simplified_solution_length", "memory" } ) {
         for( std::size_t a = 0; a < m_db.attributes.size(); ++a ) {
            if( m_db.attributes[ a ].column == name ) {
               shown.push_back( a );
            }
         }
      }
   }
   else {
      for( std::size_t a = 0; a < m_db.attributes.size(); ++a ) {
         if( attribute_selected( m_db.attributes[ a ].column ) ) {
            shown.push_back( a );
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
   for( auto a : shown ) {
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
      const chart c = grouped_bar_chart( groups, series, "mean " + label, percent, attribute.column );
      figures += "<figure data-regression=\"" + h( attribute.column ) + "\"><h4>" + h( label ) + " by version</h4>" + c.svg + downloads( p.name, attribute.column, "regression", p.name + ": " + label + " by version", c ) + "</figure>\n";
   }
   if( figures.empty() ) {
      return;
   }
   m_out += "<h3>Regression across versions</h3>\n<p class=\"note\">Mean per planner and version with 95% confidence intervals (Student t); all runs of every version of this experiment.</p>\n<div class=\"wide\">\n" + figures + "</div>\n";
}

// lscpu's model name (or vendor and architecture) and CPU count; else the first line.

}  // namespace benchlog::report::detail
