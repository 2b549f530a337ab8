#include "plots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "downloads.hpp"
#include "svg.hpp"
#include "text.hpp"

namespace benchlog::report::detail {

namespace {

const char* const palette[] = {
   // Okabe & Ito (2008), without the yellow that vanishes on white...
   "#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9",
   // ... then Paul Tol's "muted" scheme, then black and the light leftovers.
   "#332288", "#117733", "#882255", "#44AA99", "#999933", "#AA4499", "#000000", "#CC6677", "#DDCC77", "#F0E442"
};

constexpr double font_size = 12;
constexpr const char* grid_colour = "#e3e3e3";
constexpr const char* axis_colour = "#666";
constexpr const char* muted_text = "#666";
constexpr const char* warning_colour = "#B34700";

double text_width( const std::string& s, double size = font_size )
{
   return static_cast< double >( display_length( s ) ) * size * 0.6;
}

// Labels are cut to fit; the full text is in the tooltip.
std::string fit( const std::string& s, double width, double size = font_size )
{
   const auto max_chars = static_cast< std::size_t >( std::max( 3.0, width / ( size * 0.6 ) ) );
   return truncate( s, max_chars );
}

double nice_step( double range, int target )
{
   const double raw = range / target;
   const double magnitude = std::pow( 10, std::floor( std::log10( raw ) ) );
   const double fraction = raw / magnitude;
   const double nice = fraction <= 1 ? 1 : fraction <= 2 ? 2 : fraction <= 2.5 ? 2.5 : fraction <= 5 ? 5 : 10;
   return nice * magnitude;
}

}  // namespace

// Outside the anonymous namespace from here to y_axis: benchlog serve's charts use them (plots.hpp).
// log_threshold: use a log scale when all values are positive and hi/lo exceeds it (0: never).
scale make_scale( double lo, double hi, double px0, double px1, double log_threshold, bool from_zero )
{
   scale s;
   s.px0 = px0;
   s.px1 = px1;
   if( !std::isfinite( lo ) || !std::isfinite( hi ) ) {
      lo = 0;
      hi = 1;
   }
   if( lo > hi ) {
      std::swap( lo, hi );
   }
   if( log_threshold > 0 && lo > 0 && hi / lo > log_threshold ) {
      s.log = true;
      const double pad = ( std::log10( hi ) - std::log10( lo ) ) * 0.04;
      s.lo = std::pow( 10, std::log10( lo ) - pad );
      s.hi = std::pow( 10, std::log10( hi ) + pad );
      return s;
   }
   if( from_zero ) {
      lo = std::min( lo, 0.0 );
      hi = std::max( hi, 0.0 );
   }
   if( hi - lo <= std::abs( hi ) * 1e-12 ) {
      const double d = hi != 0 ? std::abs( hi ) * 0.1 : 1;
      lo -= from_zero && lo == 0 ? 0 : d;
      hi += d;
   }
   s.step = nice_step( hi - lo, 5 );
   s.lo = std::floor( lo / s.step + 1e-9 ) * s.step;
   s.hi = std::ceil( hi / s.step - 1e-9 ) * s.step;
   if( s.hi <= s.lo ) {
      s.hi = s.lo + s.step;
   }
   return s;
}

std::string tick_label( double v, bool percent )
{
   if( percent ) {
      return format_number( v * 100, 3 ) + "%";
   }
   return format_number( v, 3 );
}

// The ticks of a horizontal axis whose labels do not overlap: a log axis drops its 2s
// and 5s first, then every other tick goes until the labels have room (11 px
// DejaVu Sans: digits are 7 px wide at most).
std::vector< double > spaced_ticks( const scale& x, bool percent )
{
   std::vector< double > ticks = x.ticks();
   const auto overlap = [ & ]( const std::vector< double >& t ) {
      for( std::size_t i = 1; i < t.size(); ++i ) {
         const double room = std::abs( x( t[ i ] ) - x( t[ i - 1 ] ) );
         const double need = 3.5 * static_cast< double >( tick_label( t[ i ], percent ).size() + tick_label( t[ i - 1 ], percent ).size() ) + 6;
         if( room < need ) {
            return true;
         }
      }
      return false;
   };
   if( x.log && overlap( ticks ) ) {
      std::vector< double > decades;
      for( double t : ticks ) {
         const double e = std::log10( t );
         if( std::abs( e - std::round( e ) ) < 1e-9 ) {
            decades.push_back( t );
         }
      }
      if( decades.size() >= 2 ) {
         ticks = decades;
      }
   }
   const std::vector< double > all = ticks;
   for( std::size_t every = 2; overlap( ticks ) && every < all.size(); ++every ) {
      ticks.clear();
      for( std::size_t i = 0; i < all.size(); i += every ) {
         ticks.push_back( all[ i ] );
      }
   }
   return ticks;
}

// Vertical grid lines and tick labels of a horizontal value axis.
void x_axis( svg_writer& svg, const scale& x, double top, double bottom, const std::string& label, bool percent )
{
   svg.open( "g", { { "class", "axis" } } );
   for( double t : spaced_ticks( x, percent ) ) {
      const double px = x( t );
      svg.element( "line", { { "x1", px }, { "x2", px }, { "y1", top }, { "y2", bottom }, { "stroke", grid_colour } } );
      svg.text( px, bottom + 15, tick_label( t, percent ), { { "text-anchor", "middle" } } );
   }
   svg.element( "line", { { "x1", x.px0 }, { "x2", x.px1 }, { "y1", bottom }, { "y2", bottom }, { "stroke", axis_colour } } );
   svg.text( ( x.px0 + x.px1 ) / 2, bottom + 32, label + ( x.log ? " (log scale)" : "" ), { { "text-anchor", "middle" }, { "class", "axis-label" } } );
   svg.close();
}

void y_axis( svg_writer& svg, const scale& y, double left, double right, const std::string& label, bool percent )
{
   svg.open( "g", { { "class", "axis" } } );
   for( double t : y.ticks() ) {
      const double py = y( t );
      svg.element( "line", { { "x1", left }, { "x2", right }, { "y1", py }, { "y2", py }, { "stroke", grid_colour } } );
      svg.text( left - 5, py + 4, tick_label( t, percent ), { { "text-anchor", "end" } } );
   }
   svg.element( "line", { { "x1", left }, { "x2", left }, { "y1", y.px0 }, { "y2", y.px1 }, { "stroke", axis_colour } } );
   const double mid = ( y.px0 + y.px1 ) / 2;
   svg.text( 13, mid, label + ( y.log ? " (log scale)" : "" ), { { "text-anchor", "middle" }, { "class", "axis-label" }, { "transform", "rotate(-90 13 " + coordinate( mid ) + ")" } } );
   svg.close();
}

namespace {

// Row layout of the horizontal charts: swatch and planner name on the left.
struct row_layout {
   double label_width = 0;
   double plot_left = 0;
   double plot_right = 0;
   double top = 8;
   double row_height = 26;
   double width = 0;
   double height = 0;

   [[nodiscard]] double centre( std::size_t row ) const { return top + ( static_cast< double >( row ) + 0.5 ) * row_height; }
   [[nodiscard]] double bottom( std::size_t rows ) const { return top + static_cast< double >( rows ) * row_height; }
};

template< typename Row >
row_layout layout_rows( const std::vector< Row >& rows, double width, double annotation_width, double extra_bottom = 0 )
{
   row_layout l;
   double longest = 40;
   for( const auto& r : rows ) {
      longest = std::max( longest, text_width( r.label ) );
   }
   l.label_width = std::min( longest, 150.0 );
   l.plot_left = 8 + 14 + l.label_width + 10;
   l.width = width;
   l.plot_right = width - annotation_width;
   l.height = l.bottom( rows.size() ) + 42 + extra_bottom;
   return l;
}

void row_label( svg_writer& svg, const row_layout& l, std::size_t row, const std::string& label, std::size_t colour )
{
   const double cy = l.centre( row );
   svg.open( "g" ).tooltip( label );
   svg.element( "rect", { { "x", 8 }, { "y", cy - 5 }, { "width", 10 }, { "height", 10 }, { "fill", planner_colour( colour ) } } );
   svg.text( 22, cy + 4, fit( label, l.label_width ) );
   svg.close();
}

// The "few values" marker: a median from 1 of 100 runs must not look like a median of 100.
bool few_values( std::size_t n, std::size_t runs )
{
   return n < runs && ( n < 5 || 2 * n < runs );
}

void count_annotation( svg_writer& svg, double x, double y, std::size_t n, std::size_t runs )
{
   if( n == runs && !few_values( n, runs ) ) {
      svg.text( x, y, "n=" + std::to_string( n ), { { "fill", muted_text } } );
      return;
   }
   const std::string text = "n=" + std::to_string( n ) + ( n == runs ? "" : "/" + std::to_string( runs ) );
   if( few_values( n, runs ) ) {
      svg.open( "g", { { "class", "few" } } ).tooltip( "only " + std::to_string( n ) + " of " + std::to_string( runs ) + " runs have a value" );
      svg.element( "path", { { "d", path_data().move( x + 5, y - 10 ).line( x + 10.5, y ).line( x - 0.5, y ).close().str() }, { "fill", warning_colour } } );
      svg.text( x + 5, y - 1, "!", { { "fill", "#fff" }, { "font-size", 8 }, { "text-anchor", "middle" }, { "font-weight", "bold" } } );
      svg.text( x + 14, y, text, { { "fill", warning_colour }, { "font-weight", "bold" } } );
      svg.close();
      return;
   }
   svg.text( x, y, text, { { "fill", muted_text } } );
}

// Once the palette repeats, lines of the second round are dashed.
const char* dashes( std::size_t colour )
{
   return colour < std::size( palette ) ? "none" : colour < 2 * std::size( palette ) ? "6 3" : "2 2";
}

double luminance( const std::string& hex )
{
   if( hex.size() != 7 || hex[ 0 ] != '#' ) {
      return 1;
   }
   const auto channel = [ & ]( std::size_t i ) { return std::stoi( hex.substr( i, 2 ), nullptr, 16 ) / 255.0; };
   return 0.2126 * channel( 1 ) + 0.7152 * channel( 3 ) + 0.0722 * channel( 5 );
}

}  // namespace

const char* planner_colour( std::size_t index )
{
   return palette[ index % std::size( palette ) ];
}

std::size_t palette_size()
{
   return std::size( palette );
}

chart box_plot( const std::vector< box_row >& rows, const std::string& axis_label )
{
   std::string csv = csv_row( { "planner", "statistic", "value" } );
   const row_layout l = layout_rows( rows, 440, 74 );
   double lo = std::numeric_limits< double >::infinity();
   double hi = -lo;
   for( const auto& r : rows ) {
      if( r.summary.n > 0 ) {
         lo = std::min( lo, r.summary.min );
         hi = std::max( hi, r.summary.max );
      }
   }
   const scale x = make_scale( lo, hi, l.plot_left, l.plot_right, 1000, false );
   svg_writer svg( l.width, l.height, "box plot of " + axis_label );
   const double bottom = l.bottom( rows.size() );
   x_axis( svg, x, l.top, bottom, axis_label, false );
   for( std::size_t i = 0; i < rows.size(); ++i ) {
      const auto& r = rows[ i ];
      const auto& s = r.summary;
      const double cy = l.centre( i );
      const char* colour = planner_colour( r.colour );
      row_label( svg, l, i, r.label, r.colour );
      csv += csv_row( { r.label, "runs", std::to_string( r.runs ) } ) + csv_row( { r.label, "values", std::to_string( s.n ) } );
      if( s.n == 0 ) {
         svg.text( l.plot_left + 6, cy + 4, "no values", { { "fill", muted_text }, { "font-style", "italic" } } );
         count_annotation( svg, l.plot_right + 8, cy + 4, 0, r.runs );
         continue;
      }
      const std::pair< const char*, double > statistics[] = { { "min", s.min }, { "whisker low", s.whisker_low }, { "q1", s.q1 }, { "median", s.median }, { "q3", s.q3 }, { "whisker high", s.whisker_high }, { "max", s.max }, { "mean", s.mean } };
      for( const auto& [ name, value ] : statistics ) {
         csv += csv_row( { r.label, name, csv_number( value ) } );
      }
      svg.open( "g" ).tooltip( r.label + ": median " + format_number( s.median ) + ", quartiles " + format_number( s.q1 ) + " – " + format_number( s.q3 ) + ", whiskers " + format_number( s.whisker_low ) + " – " + format_number( s.whisker_high ) + ", mean " + format_number( s.mean ) + ", n=" + std::to_string( s.n ) + " of " + std::to_string( r.runs ) + " runs" );
      svg.element( "path", { { "d", path_data().move( x( s.whisker_low ), cy ).line( x( s.q1 ), cy ).move( x( s.q3 ), cy ).line( x( s.whisker_high ), cy ).move( x( s.whisker_low ), cy - 5 ).line( x( s.whisker_low ), cy + 5 ).move( x( s.whisker_high ), cy - 5 ).line( x( s.whisker_high ), cy + 5 ).str() }, { "stroke", colour }, { "stroke-width", 1.5 }, { "fill", "none" } } );
      svg.element( "rect", { { "x", x( s.q1 ) }, { "y", cy - 8 }, { "width", std::max( 1.0, x( s.q3 ) - x( s.q1 ) ) }, { "height", 16 }, { "fill", colour }, { "fill-opacity", 0.3 }, { "stroke", colour }, { "stroke-width", 1.5 } } );
      svg.element( "line", { { "x1", x( s.median ) }, { "x2", x( s.median ) }, { "y1", cy - 9 }, { "y2", cy + 9 }, { "stroke", "#111" }, { "stroke-width", 2.5 } } );
      svg.element( "circle", { { "cx", x( s.mean ) }, { "cy", cy }, { "r", 2.5 }, { "fill", "#fff" }, { "stroke", "#111" } } );
      // Outliers: one mark per pixel, all in one path.
      path_data marks;
      double last = -1;
      for( double v : r.outliers ) {
         const double px = std::round( x( v ) );
         if( px != last ) {
            marks.move( px, cy ).line( px, cy );
            csv += csv_row( { r.label, "outlier", csv_number( v ) } );
            last = px;
         }
      }
      if( !marks.empty() ) {
         svg.element( "path", { { "d", marks.str() }, { "stroke", colour }, { "stroke-width", 5 }, { "stroke-linecap", "round" }, { "stroke-opacity", 0.55 } } );
      }
      svg.close();
      count_annotation( svg, l.plot_right + 8, cy + 4, s.n, r.runs );
   }
   return { svg.finish(), std::move( csv ) };
}

chart share_chart( const std::vector< share_row >& rows )
{
   std::string csv = csv_row( { "planner", "runs", "values", "true", "share" } );
   const row_layout l = layout_rows( rows, 440, 74 );
   const scale x = make_scale( 0, 1, l.plot_left, l.plot_right, 0, true );
   svg_writer svg( l.width, l.height, "share of true values" );
   const double bottom = l.bottom( rows.size() );
   x_axis( svg, x, l.top, bottom, "runs with value true", true );
   for( std::size_t i = 0; i < rows.size(); ++i ) {
      const auto& r = rows[ i ];
      const double cy = l.centre( i );
      row_label( svg, l, i, r.label, r.colour );
      csv += csv_row( { r.label, std::to_string( r.runs ), std::to_string( r.values ), std::to_string( r.trues ), r.values ? csv_number( static_cast< double >( r.trues ) / static_cast< double >( r.values ) ) : "" } );
      if( r.values == 0 ) {
         svg.text( l.plot_left + 6, cy + 4, "no values", { { "fill", muted_text }, { "font-style", "italic" } } );
         count_annotation( svg, l.plot_right + 8, cy + 4, 0, r.runs );
         continue;
      }
      const double share = static_cast< double >( r.trues ) / static_cast< double >( r.values );
      const double end = x( share );
      const std::string pct = format_number( share * 100, 3 ) + "%";
      svg.open( "g" ).tooltip( r.label + ": " + pct + " true (" + std::to_string( r.trues ) + " of " + std::to_string( r.values ) + " values, " + std::to_string( r.runs - r.values ) + " runs without a value)" );
      svg.element( "rect", { { "x", l.plot_left }, { "y", cy - 8 }, { "width", std::max( 0.0, end - l.plot_left ) }, { "height", 16 }, { "fill", planner_colour( r.colour ) }, { "fill-opacity", 0.85 } } );
      // The share beside the bar, or inside its end when the bar is long.
      const double w = text_width( pct, 11 );
      if( end + 4 + w <= l.plot_right ) {
         svg.text( end + 4, cy + 4, pct, { { "font-size", 11 } } );
      }
      else {
         svg.text( end - 4, cy + 4, pct, { { "font-size", 11 }, { "text-anchor", "end" }, { "fill", luminance( planner_colour( r.colour ) ) < 0.45 ? "#fff" : "#111" } } );
      }
      svg.close();
      count_annotation( svg, l.plot_right + 8, cy + 4, r.values, r.runs );
   }
   return { svg.finish(), std::move( csv ) };
}

chart stacked_chart( const std::vector< stack_row >& rows, const std::vector< stack_category >& categories )
{
   std::string csv = csv_row( { "planner", "value", "label", "runs" } );
   // Legend rows below the chart, laid out like words in a paragraph.
   const double width = 440;
   std::vector< std::pair< double, double > > legend_positions;
   double lx = 8;
   double ly = 0;
   for( const auto& c : categories ) {
      const double w = 18 + std::min( text_width( c.label ), 200.0 ) + 14;
      if( lx + w > width - 4 && lx > 8 ) {
         lx = 8;
         ly += 18;
      }
      legend_positions.emplace_back( lx, ly );
      lx += w;
   }
   const row_layout l = layout_rows( rows, width, 46, ly + 22 );
   const scale x = make_scale( 0, 1, l.plot_left, l.plot_right, 0, true );
   svg_writer svg( l.width, l.height, "stacked bars" );
   const double bottom = l.bottom( rows.size() );
   x_axis( svg, x, l.top, bottom, "share of runs", true );
   for( std::size_t i = 0; i < rows.size(); ++i ) {
      const auto& r = rows[ i ];
      const double cy = l.centre( i );
      row_label( svg, l, i, r.label, r.colour );
      std::size_t total = 0;
      for( auto c : r.counts ) {
         total += c;
      }
      if( total == 0 ) {
         svg.text( l.plot_left + 6, cy + 4, "no runs", { { "fill", muted_text }, { "font-style", "italic" } } );
         continue;
      }
      double start = 0;
      for( std::size_t c = 0; c < r.counts.size() && c < categories.size(); ++c ) {
         if( r.counts[ c ] == 0 ) {
            continue;
         }
         csv += csv_row( { r.label, categories[ c ].value, categories[ c ].label, std::to_string( r.counts[ c ] ) } );
         const double share = static_cast< double >( r.counts[ c ] ) / static_cast< double >( total );
         const double x0 = x( start );
         const double x1 = x( start + share );
         svg.open( "g" ).tooltip( r.label + ": " + categories[ c ].label + " " + std::to_string( r.counts[ c ] ) + " of " + std::to_string( total ) + " runs (" + format_number( share * 100, 3 ) + "%)" );
         svg.element( "rect", { { "x", x0 }, { "y", cy - 9 }, { "width", x1 - x0 }, { "height", 18 }, { "fill", categories[ c ].colour }, { "stroke", "#fff" }, { "stroke-width", 0.5 } } );
         const std::string pct = format_number( share * 100, 2 ) + "%";
         if( x1 - x0 > text_width( pct, 10 ) + 4 ) {
            svg.text( ( x0 + x1 ) / 2, cy + 3.5, pct, { { "text-anchor", "middle" }, { "font-size", 10 }, { "fill", luminance( categories[ c ].colour ) < 0.45 ? "#fff" : "#111" } } );
         }
         svg.close();
         start += share;
      }
      svg.text( l.plot_right + 8, cy + 4, std::to_string( total ), { { "fill", muted_text } } );
   }
   const double legend_top = bottom + 46;
   for( std::size_t c = 0; c < categories.size(); ++c ) {
      const auto [ px, py ] = legend_positions[ c ];
      svg.element( "rect", { { "x", px }, { "y", legend_top + py - 9 }, { "width", 12 }, { "height", 12 }, { "fill", categories[ c ].colour } } );
      svg.text( px + 17, legend_top + py + 1, fit( categories[ c ].label, 200 ) );
   }
   return { svg.finish(), std::move( csv ) };
}

chart line_chart( const std::vector< line_series >& series, const line_chart_options& o )
{
   const bool ecdf = std::any_of( series.begin(), series.end(), []( const line_series& s ) { return !s.ecdf_values.empty() || s.ecdf_total > 0; } );
   const bool banded = std::any_of( series.begin(), series.end(), []( const line_series& s ) { return !s.band_low.empty(); } );
   std::vector< std::string > header{ "planner", o.x_column.empty() ? o.x_label : o.x_column };
   if( ecdf ) {
      header.emplace_back( "share of runs" );
   }
   else {
      header.push_back( o.y_column.empty() ? o.y_label : o.y_column );
      if( banded ) {
         header.insert( header.end(), { "95% CI low", "95% CI high" } );
      }
   }
   std::string csv = csv_row( header );
   double legend_width = 0;
   for( const auto& s : series ) {
      legend_width = std::max( legend_width, std::min( text_width( s.label ), 150.0 ) + 28 );
   }
   const double left = 62;
   const double right = o.width - legend_width - 12;
   const double top = 14;
   // Tall enough for the legend.
   const double height = std::max( o.height, top + 6 + 17 * static_cast< double >( series.size() ) + 10 );
   const double bottom = height - 44;

   double x_lo = std::numeric_limits< double >::infinity();
   double x_hi = -x_lo;
   double y_lo = x_lo;
   double y_hi = -x_lo;
   bool non_negative = true;
   for( const auto& s : series ) {
      for( const auto& p : s.points ) {
         non_negative = non_negative && ( std::isnan( p.y ) || p.y >= 0 );
      }
   }
   for( const auto& s : series ) {
      for( std::size_t i = 0; i < s.points.size(); ++i ) {
         const auto& p = s.points[ i ];
         if( std::isnan( p.y ) ) {
            continue;
         }
         x_lo = std::min( x_lo, p.x );
         x_hi = std::max( x_hi, p.x );
         y_lo = std::min( y_lo, p.y );
         y_hi = std::max( y_hi, p.y );
         if( i < s.band_low.size() && std::isfinite( s.band_low[ i ] ) ) {
            // A band of non-negative means is cut at zero (counts, costs).
            y_lo = std::min( y_lo, non_negative ? std::max( 0.0, s.band_low[ i ] ) : s.band_low[ i ] );
            y_hi = std::max( y_hi, s.band_high[ i ] );
         }
      }
      for( double v : s.ecdf_values ) {
         x_lo = std::min( x_lo, v );
         x_hi = std::max( x_hi, v );
      }
   }
   if( !std::isnan( o.x_min ) ) {
      x_lo = std::min( x_lo, o.x_min );
   }
   if( !std::isnan( o.x_max ) ) {
      x_hi = std::max( x_hi, o.x_max );
   }
   if( o.x_marker > 0 ) {
      x_hi = std::max( x_hi, o.x_marker );
   }
   if( o.y_percent ) {
      y_lo = 0;
      y_hi = 1;
   }
   const scale x = make_scale( x_lo, x_hi, left, right, o.x_allow_log ? 100 : 0, false );
   const scale y = make_scale( y_lo, y_hi, bottom, top, 0, o.y_from_zero );

   svg_writer svg( o.width, height, o.y_label + " over " + o.x_label );
   x_axis( svg, x, top, bottom, o.x_label, false );
   y_axis( svg, y, left, right, o.y_label, o.y_percent );
   if( o.x_marker > 0 ) {
      const double px = x( o.x_marker );
      svg.element( "line", { { "x1", px }, { "x2", px }, { "y1", top }, { "y2", bottom }, { "stroke", "#444" }, { "stroke-dasharray", "4 3" } } );
      svg.text( px - 4, top + 10, o.x_marker_label, { { "text-anchor", "end" }, { "fill", "#444" }, { "font-size", 11 } } );
   }
   for( const auto& s : series ) {
      const char* colour = planner_colour( s.colour );
      svg.open( "g" ).tooltip( s.label );
      if( !s.ecdf_values.empty() || s.ecdf_total > 0 ) {
         // Steps at pixel resolution: one vertical segment per pixel column.
         path_data d;
         double px = x.px0;
         double py = y( 0 );
         d.move( px, py );
         std::size_t count = 0;
         for( std::size_t i = 0; i < s.ecdf_values.size(); ++i ) {
            ++count;
            if( i + 1 < s.ecdf_values.size() && std::round( x( s.ecdf_values[ i + 1 ] ) * 2 ) == std::round( x( s.ecdf_values[ i ] ) * 2 ) ) {
               continue;
            }
            const double nx = x( s.ecdf_values[ i ] );
            const double share = static_cast< double >( count ) / static_cast< double >( std::max< std::size_t >( 1, s.ecdf_total ) );
            const double ny = y( share );
            csv += csv_row( { s.label, csv_number( s.ecdf_values[ i ] ), csv_number( share ) } );
            d.line( nx, py ).line( nx, ny );
            px = nx;
            py = ny;
         }
         d.line( x.px1, py );
         svg.element( "path", { { "d", d.str() }, { "stroke", colour }, { "stroke-width", 2 }, { "fill", "none" }, { "stroke-dasharray", dashes( s.colour ) } } );
      }
      else {
         for( std::size_t k = 0; k < s.points.size(); ++k ) {
            if( !std::isnan( s.points[ k ].y ) ) {
               std::vector< std::string > row{ s.label, csv_number( s.points[ k ].x ), csv_number( s.points[ k ].y ) };
               if( banded ) {
                  const bool has = k < s.band_low.size() && std::isfinite( s.band_low[ k ] );
                  row.push_back( has ? csv_number( s.band_low[ k ] ) : "" );
                  row.push_back( has ? csv_number( s.band_high[ k ] ) : "" );
               }
               csv += csv_row( row );
            }
         }
         // Bands first, then lines; NaN breaks both.
         std::size_t i = 0;
         while( i < s.points.size() ) {
            if( std::isnan( s.points[ i ].y ) ) {
               ++i;
               continue;
            }
            std::size_t j = i;
            while( j < s.points.size() && !std::isnan( s.points[ j ].y ) ) {
               ++j;
            }
            if( !s.band_low.empty() ) {
               path_data band;
               bool any = false;
               for( std::size_t k = i; k < j; ++k ) {
                  const double high = std::isfinite( s.band_high[ k ] ) ? s.band_high[ k ] : s.points[ k ].y;
                  any = any || std::isfinite( s.band_high[ k ] );
                  k == i ? band.move( x( s.points[ k ].x ), y( high ) ) : band.line( x( s.points[ k ].x ), y( high ) );
               }
               for( std::size_t k = j; k-- > i; ) {
                  double low = std::isfinite( s.band_low[ k ] ) ? s.band_low[ k ] : s.points[ k ].y;
                  low = non_negative ? std::max( 0.0, low ) : low;
                  band.line( x( s.points[ k ].x ), y( low ) );
               }
               if( any && j - i > 1 ) {
                  svg.element( "path", { { "d", band.close().str() }, { "fill", colour }, { "fill-opacity", 0.16 }, { "stroke", "none" } } );
               }
            }
            if( j - i == 1 ) {
               svg.element( "circle", { { "cx", x( s.points[ i ].x ) }, { "cy", y( s.points[ i ].y ) }, { "r", 2.5 }, { "fill", colour } } );
            }
            else {
               path_data line;
               for( std::size_t k = i; k < j; ++k ) {
                  k == i ? line.move( x( s.points[ k ].x ), y( s.points[ k ].y ) ) : line.line( x( s.points[ k ].x ), y( s.points[ k ].y ) );
               }
               svg.element( "path", { { "d", line.str() }, { "stroke", colour }, { "stroke-width", 2 }, { "fill", "none" }, { "stroke-linejoin", "round" }, { "stroke-dasharray", dashes( s.colour ) } } );
            }
            i = j;
         }
      }
      svg.close();
   }
   // Legend.
   double ly = top + 6;
   for( const auto& s : series ) {
      const double lx = right + 14;
      svg.open( "g" ).tooltip( s.label );
      svg.element( "line", { { "x1", lx }, { "x2", lx + 16 }, { "y1", ly }, { "y2", ly }, { "stroke", planner_colour( s.colour ) }, { "stroke-width", 3 }, { "stroke-dasharray", dashes( s.colour ) } } );
      svg.text( lx + 21, ly + 4, fit( s.label, 150 ) );
      svg.close();
      ly += 17;
   }
   return { svg.finish(), std::move( csv ) };
}

chart grouped_bar_chart( const std::vector< bar_group >& groups, const std::vector< bar_series >& series, const std::string& y_label, bool y_percent, const std::string& column )
{
   std::string csv = csv_row( { "planner", "version", "runs with a value", "mean " + column, "95% CI low", "95% CI high" } );
   double legend_width = 0;
   for( const auto& s : series ) {
      legend_width = std::max( legend_width, std::min( text_width( s.label ), 150.0 ) + 28 );
   }
   const double width = 596;
   const double height = 300;
   const double left = 62;
   const double right = width - legend_width - 12;
   const double top = 14;
   const double bottom = height - 44;
   double lo = 0;
   double hi = y_percent ? 1 : 0;
   for( const auto& g : groups ) {
      for( const auto& b : g.bars ) {
         if( b.value.n == 0 ) {
            continue;
         }
         const double hw = std::isfinite( b.value.half_width ) ? b.value.half_width : 0;
         lo = std::min( lo, b.value.mean - hw );
         hi = std::max( hi, b.value.mean + hw );
      }
   }
   // Error bars of non-negative means may dip below zero; the axis need not.
   bool non_negative = true;
   for( const auto& g : groups ) {
      for( const auto& b : g.bars ) {
         non_negative = non_negative && ( b.value.n == 0 || b.value.mean >= 0 );
      }
   }
   const scale y = make_scale( non_negative ? 0 : lo, hi, bottom, top, 0, true );
   svg_writer svg( width, height, "mean " + y_label + " per version" );
   y_axis( svg, y, left, right, y_label, y_percent );
   const double group_width = ( right - left ) / static_cast< double >( std::max< std::size_t >( 1, groups.size() ) );
   for( std::size_t gi = 0; gi < groups.size(); ++gi ) {
      const auto& g = groups[ gi ];
      const double g0 = left + group_width * static_cast< double >( gi );
      const double bar_width = group_width * 0.8 / static_cast< double >( std::max< std::size_t >( 1, g.bars.size() ) );
      for( std::size_t bi = 0; bi < g.bars.size(); ++bi ) {
         const auto& b = g.bars[ bi ];
         const auto& s = series[ b.series ];
         const double bx = g0 + group_width * 0.1 + bar_width * static_cast< double >( bi );
         if( b.value.n == 0 ) {
            continue;
         }
         const bool ci = std::isfinite( b.value.half_width );
         csv += csv_row( { s.label, g.label, std::to_string( b.value.n ), csv_number( b.value.mean ), ci ? csv_number( b.value.mean - b.value.half_width ) : "", ci ? csv_number( b.value.mean + b.value.half_width ) : "" } );
         const double y0 = y( 0 );
         const double ym = y( b.value.mean );
         svg.open( "g" ).tooltip( s.label + ", " + g.label + ": mean " + ( y_percent ? format_number( b.value.mean * 100, 3 ) + "%" : format_number( b.value.mean ) ) + ( std::isfinite( b.value.half_width ) ? " ± " + ( y_percent ? format_number( b.value.half_width * 100, 3 ) + "%" : format_number( b.value.half_width ) ) + " (95% CI, Student t)" : " (one run: no interval)" ) + ", n=" + std::to_string( b.value.n ) );
         svg.element( "rect", { { "x", bx + 1 }, { "y", std::min( y0, ym ) }, { "width", std::max( 1.0, bar_width - 2 ) }, { "height", std::abs( y0 - ym ) }, { "fill", planner_colour( s.colour ) }, { "fill-opacity", 0.8 } } );
         if( std::isfinite( b.value.half_width ) ) {
            const double cx = bx + bar_width / 2;
            const double ya = y( b.value.mean - b.value.half_width );
            const double yb = y( b.value.mean + b.value.half_width );
            const double cap = std::min( 5.0, bar_width / 3 );
            svg.element( "path", { { "d", path_data().move( cx, ya ).line( cx, yb ).move( cx - cap, ya ).line( cx + cap, ya ).move( cx - cap, yb ).line( cx + cap, yb ).str() }, { "stroke", "#111" }, { "stroke-width", 1.2 }, { "fill", "none" } } );
         }
         svg.close();
      }
      svg.open( "g" ).tooltip( g.label );
      svg.text( g0 + group_width / 2, bottom + 16, fit( g.label, group_width - 4 ), { { "text-anchor", "middle" } } );
      svg.close();
   }
   svg.element( "line", { { "x1", left }, { "x2", right }, { "y1", y( 0 ) }, { "y2", y( 0 ) }, { "stroke", axis_colour } } );
   svg.text( ( left + right ) / 2, bottom + 34, "version", { { "text-anchor", "middle" }, { "class", "axis-label" } } );
   double ly = top + 6;
   for( const auto& s : series ) {
      const double lx = right + 14;
      svg.open( "g" ).tooltip( s.label );
      svg.element( "rect", { { "x", lx }, { "y", ly - 6 }, { "width", 12 }, { "height", 12 }, { "fill", planner_colour( s.colour ) } } );
      svg.text( lx + 17, ly + 4, fit( s.label, 150 ) );
      svg.close();
      ly += 17;
   }
   return { svg.finish(), std::move( csv ) };
}

}  // namespace benchlog::report::detail
