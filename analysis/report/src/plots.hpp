// The charts of the report, each an inline <svg> string and the CSV of what it draws
// (the figure's downloads, downloads.hpp). Every chart summarises:
// its size does not grow with the number of runs (box plots draw at most one
// outlier mark per pixel, ECDFs one step per pixel column).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "statistics.hpp"

namespace benchlog::report::detail {

// Colour of planner i: Okabe & Ito's colour-blind-safe palette, then Paul Tol's
// "muted" colours; cycles after 16 planners.
const char* planner_colour( std::size_t index );
std::size_t palette_size();

// A linear or logarithmic mapping from data to pixels, with its ticks (also
// used by the charts of benchlog serve).
struct scale {
   double lo = 0;
   double hi = 1;
   bool log = false;
   double px0 = 0;
   double px1 = 1;
   double step = 0.25;

   [[nodiscard]] double operator()( double v ) const
   {
      double t = 0;
      if( log ) {
         v = std::max( v, lo );
         t = ( std::log10( v ) - std::log10( lo ) ) / ( std::log10( hi ) - std::log10( lo ) );
      }
      else {
         t = ( v - lo ) / ( hi - lo );
      }
      t = std::clamp( t, -0.02, 1.02 );
      return px0 + t * ( px1 - px0 );
   }

   [[nodiscard]] std::vector< double > ticks() const
   {
      std::vector< double > out;
      if( log ) {
         const int first = static_cast< int >( std::ceil( std::log10( lo ) - 1e-9 ) );
         const int last = static_cast< int >( std::floor( std::log10( hi ) + 1e-9 ) );
         const bool minor = last - first < 2;
         for( int e = first - 1; e <= last; ++e ) {
            for( double m : { 1.0, 2.0, 5.0 } ) {
               if( m != 1 && !minor ) {
                  continue;
               }
               const double v = m * std::pow( 10, e );
               if( v >= lo * ( 1 - 1e-9 ) && v <= hi * ( 1 + 1e-9 ) ) {
                  out.push_back( v );
               }
            }
         }
         return out;
      }
      const double first = std::ceil( lo / step - 1e-9 );
      for( double k = first; k * step <= hi + step * 1e-9; k += 1 ) {
         out.push_back( std::abs( k ) < 1e-12 ? 0 : k * step );
      }
      return out;
   }
};

// log_threshold: use a log scale when all values are positive and hi/lo exceeds it (0: never).
scale make_scale( double lo, double hi, double px0, double px1, double log_threshold, bool from_zero );

class svg_writer;
// Grid lines, tick labels and the axis label of a horizontal (x) or vertical (y) value axis.
void x_axis( svg_writer& svg, const scale& x, double top, double bottom, const std::string& label, bool percent );
void y_axis( svg_writer& svg, const scale& y, double left, double right, const std::string& label, bool percent );

// A chart: its inline <svg> and the CSV of exactly the data it draws.
struct chart {
   std::string svg;
   std::string csv;
};

// Horizontal box plots, one row per planner. CSV: planner,statistic,value (runs, values,
// min, whisker low, q1, median, q3, whisker high, max, mean; an `outlier` row per mark).
struct box_row {
   std::string label;
   std::size_t colour = 0;
   std::size_t runs = 0;             // runs of the planner (n below it = missing values)
   box_summary summary;              // of the usable values
   std::vector< double > outliers;   // values beyond the whiskers
};
chart box_plot( const std::vector< box_row >& rows, const std::string& axis_label );

// Horizontal bars of the share of true values (booleans). CSV: planner,runs,values,true,share.
struct share_row {
   std::string label;
   std::size_t colour = 0;
   std::size_t runs = 0;
   std::size_t values = 0;  // usable values
   std::size_t trues = 0;
};
chart share_chart( const std::vector< share_row >& rows );

// 100% stacked horizontal bars of enum values (e.g. status), with a legend.
// CSV: planner,value,label,runs (the categories a planner has).
struct stack_category {
   std::string label;
   std::string colour;
   std::string value;   // the enum value(s) of the category, for the CSV ("" = no value)
};
struct stack_row {
   std::string label;
   std::size_t colour = 0;
   std::vector< std::size_t > counts;  // per category
};
chart stacked_chart( const std::vector< stack_row >& rows, const std::vector< stack_category >& categories );

// Line charts: ECDFs, progress means with confidence bands, counts per bin. CSV: planner,
// x_column, then `share of runs` (an ECDF: one row per step drawn) or y_column and, with a
// band, `95% CI low`, `95% CI high` (one row per point).
struct point {
   double x = 0;
   double y = 0;
};
struct line_series {
   std::string label;
   std::size_t colour = 0;
   std::vector< point > points;      // polyline (missing stretches: NaN y breaks the line)
   std::vector< double > band_low;   // optional band, aligned with points
   std::vector< double > band_high;
   // ECDF mode (points empty): sorted values and the number of runs they are out of.
   std::vector< double > ecdf_values;
   std::size_t ecdf_total = 0;
};
struct line_chart_options {
   std::string x_label;
   std::string y_label;
   std::string x_column;          // CSV header of x and y; empty = the axis label
   std::string y_column;
   bool y_percent = false;        // y in [0, 1] shown as %
   bool x_allow_log = false;      // log x when the values span more than two decades
   bool y_from_zero = false;
   double x_marker = -1;          // dashed vertical line (time limit) if > 0
   std::string x_marker_label;
   double x_min = 0;              // x range; NaN = from the data
   double x_max = 0;
   double width = 596;
   double height = 300;
};
chart line_chart( const std::vector< line_series >& series, const line_chart_options& options );

// Grouped vertical bars with error bars: groups (versions) by planner. CSV: planner,version,
// runs with a value,mean COLUMN,95% CI low,95% CI high (benchlog serve's regression CSV).
struct grouped_bar {
   std::size_t series = 0;  // index into the series labels
   mean_interval value;
};
struct bar_group {
   std::string label;
   std::vector< grouped_bar > bars;
};
struct bar_series {
   std::string label;
   std::size_t colour = 0;
};
chart grouped_bar_chart( const std::vector< bar_group >& groups, const std::vector< bar_series >& series, const std::string& y_label, bool y_percent, const std::string& column );

}  // namespace benchlog::report::detail
