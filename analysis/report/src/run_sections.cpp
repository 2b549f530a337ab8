// The sections about the runs of the shown version: summary table, time to
// solve, and a plot per run attribute.
#include "builder.hpp"

#include "svg.hpp"
#include "text.hpp"

namespace benchlog::report::detail {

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
   o.x_column = time.column;
   o.width = 860;
   o.height = 320;
   const chart c = line_chart( series, o );
   m_out += "<h3>Time to solve</h3>\n<figure class=\"solve\">" + c.svg + downloads( p.name, time.column, "cdf", p.name + ": solved within time", c ) + "<figcaption>Empirical distribution of the solve time: the share of " + ( solved != nullptr ? "all runs solved within t seconds. Unsolved runs never count, so a curve ends at the planner's solved rate." : "runs with a time (no solved column: every run is counted as solved)." ) + " Steps are drawn at pixel resolution.</figcaption></figure>\n";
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
      chart plot;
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
         plot = box_plot( rows, label + unit_suffix( attribute.column ) );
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
         plot = share_chart( rows );
      }
      else if( attribute.kind == attribute_kind::enumeration ) {
         const auto it = m_db.enums.count( attribute.column ) > 0 ? m_db.enums.find( attribute.column ) : m_db.enums.find( label );
         std::vector< stack_category > categories;
         std::map< std::string, std::size_t > by_description;
         std::map< std::int64_t, std::size_t > by_value;
         for( const auto& v : it->second ) {
            auto [ d, inserted ] = by_description.emplace( v.description, categories.size() );
            if( inserted ) {
               categories.push_back( { v.description, category_colour( v.description, categories.size() ), std::to_string( v.value ) } );
            }
            else {
               categories[ d->second ].value += " " + std::to_string( v.value );  // one description, several values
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
                     categories.push_back( { "no value", "#dddddd", "" } );
                  }
                  category = missing_category;
               }
               else if( v == std::floor( v ) && std::fabs( v ) < 9e18 && by_value.count( static_cast< std::int64_t >( v ) ) > 0 ) {
                  category = by_value[ static_cast< std::int64_t >( v ) ];
               }
               else {
                  auto [ u, inserted ] = unknown_values.emplace( v, categories.size() );
                  if( inserted ) {
                     categories.push_back( { "value " + format_number( v, 6 ) + " (no description)", category_colour( "", categories.size() - enum_categories + 3 ), csv_number( v ) } );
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
         plot = stacked_chart( rows, shown );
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
      cards += "<figure data-attribute=\"" + h( attribute.column ) + "\"><h4>" + h( label ) + h( unit_suffix( attribute.column ) ) + "</h4>" + plot.svg +
               downloads( p.name, attribute.column, attribute.kind == attribute_kind::numeric ? "box" : "bars", p.name + ": " + label + unit_suffix( attribute.column ), plot ) + ( note.empty() ? "" : "<figcaption>" + h( note ) + "</figcaption>" ) + "</figure>\n";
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


}  // namespace benchlog::report::detail
