#include "charts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "plots.hpp"
#include "svg.hpp"
#include "text.hpp"

namespace benchlog::serve::detail {

using report::detail::coordinate;
using report::detail::format_number;
using report::detail::make_scale;
using report::detail::path_data;
using report::detail::planner_colour;
using report::detail::scale;
using report::detail::svg_writer;
using report::detail::truncate;

namespace {

constexpr double font = 12;
constexpr const char* muted = "#666";
constexpr double inf = std::numeric_limits< double >::infinity();

double text_width( const std::string& s, double size = font )
{
   return static_cast< double >( report::detail::display_length( s ) ) * size * 0.6;
}

std::string fit( const std::string& s, double width, double size = font )
{
   return truncate( s, static_cast< std::size_t >( std::max( 3.0, width / ( size * 0.6 ) ) ) );
}

// The figure: a legend row on top, then panels in a grid (one per value of the
// "all (separate)" parameters), each drawn in its own coordinates.
struct legend_entry {
   std::string label;
   std::string colour;
   bool line = false;
};

class figure {
public:
   figure( const chart_frame& f, std::size_t panels, const std::vector< legend_entry >& legend, double min_panel_height, const std::string& label )
      : m_frame( f ), m_panels( std::max< std::size_t >( 1, panels ) )
   {
      // Legend entries laid out like words.
      double x = 8, y = 14;
      for( const auto& e : legend ) {
         const double w = 20 + std::min( text_width( e.label ), 180.0 ) + 14;
         if( x + w > f.width - 4 && x > 8 ) {
            x = 8;
            y += 18;
         }
         m_legend.push_back( { x, y } );
         x += w;
      }
      m_legend_height = legend.empty() ? 4 : y + 10;
      m_columns = m_panels == 1 ? 1 : ( f.width >= 560 ? 2 : 1 );
      m_rows = ( m_panels + m_columns - 1 ) / m_columns;
      m_panel_width = f.width / static_cast< double >( m_columns );
      m_panel_height = std::max( min_panel_height, ( f.height - m_legend_height ) / static_cast< double >( m_rows ) );
      const double height = m_legend_height + m_panel_height * static_cast< double >( m_rows );
      m_svg = std::make_unique< svg_writer >( f.width, height, label );
      for( std::size_t i = 0; i < legend.size(); ++i ) {
         const auto [ lx, ly ] = m_legend[ i ];
         m_svg->open( "g", { { "class", "legend" } } ).tooltip( legend[ i ].label );
         if( legend[ i ].line ) {
            m_svg->element( "line", { { "x1", lx }, { "x2", lx + 14 }, { "y1", ly - 4 }, { "y2", ly - 4 }, { "stroke", legend[ i ].colour }, { "stroke-width", 3 } } );
         }
         else {
            m_svg->element( "rect", { { "x", lx }, { "y", ly - 10 }, { "width", 12 }, { "height", 12 }, { "fill", legend[ i ].colour } } );
         }
         m_svg->text( lx + 18, ly, fit( legend[ i ].label, 180 ) );
         m_svg->close();
      }
   }

   svg_writer& svg() { return *m_svg; }
   [[nodiscard]] double width() const { return m_panel_width; }
   [[nodiscard]] double height() const { return m_panel_height; }

   // Opens panel i (a <g class="panel"> translated to its cell); its title on top.
   void open_panel( std::size_t i, const std::string& value )
   {
      const double x = m_panel_width * static_cast< double >( i % m_columns );
      const double y = m_legend_height + m_panel_height * static_cast< double >( i / m_columns );
      m_svg->open( "g", { { "class", "panel" }, { "data-value", value }, { "transform", "translate(" + coordinate( x ) + " " + coordinate( y ) + ")" } } );
      if( !value.empty() ) {
         m_svg->text( m_panel_width / 2, 14, fit( value, m_panel_width - 10 ), { { "text-anchor", "middle" }, { "font-weight", "bold" } } );
      }
   }
   void close_panel() { m_svg->close(); }
   [[nodiscard]] double top() const { return m_panels > 1 ? 26 : 10; }

   std::string finish()
   {
      std::string out = m_svg->finish();
      // The root's markers and its font (a download stands alone, without the page's CSS).
      std::string root = " data-kind=\"" + report::detail::escape( m_frame.kind ) + "\" data-attribute=\"" + report::detail::escape( m_frame.attribute ) + "\" data-planners=\"" + report::detail::escape( m_frame.planners ) + "\" font-family=\"DejaVu Sans, Verdana, sans-serif\" font-size=\"12\"";
      out.insert( 4, root );
      return out;
   }

private:
   chart_frame m_frame;
   std::size_t m_panels;
   std::vector< std::pair< double, double > > m_legend;
   double m_legend_height = 0;
   std::size_t m_columns = 1, m_rows = 1;
   double m_panel_width = 0, m_panel_height = 0;
   std::unique_ptr< svg_writer > m_svg;
};

// Category labels under a categorical x axis (planners), cut to their slot.
void category_labels( svg_writer& svg, const std::vector< std::string >& labels, const std::vector< double >& centres, double slot, double y )
{
   for( std::size_t i = 0; i < labels.size(); ++i ) {
      svg.open( "g", { { "class", "category" } } ).tooltip( labels[ i ] );
      svg.text( centres[ i ], y, fit( labels[ i ], slot - 4 ), { { "text-anchor", "middle" } } );
      svg.close();
   }
}

// One panel of a bar per planner on a 0..1 axis (share_chart, stack_chart):
// bar( item, cx, slot, y, bottom ) draws an item's bar at the centre cx of its slot, and
// the planners' names go under the bars.
template< typename Item, typename Bar >
void fraction_panel( figure& fig, std::size_t index, const panel< Item >& p, const std::string& axis, Bar&& bar )
{
   auto& svg = fig.svg();
   fig.open_panel( index, p.value );
   const double left = 62, right = fig.width() - 10, top = fig.top(), bottom = fig.height() - 40;
   const scale y = make_scale( 0, 1, bottom, top, 0, true );
   report::detail::y_axis( svg, y, left, right, axis, true );
   const double slot = ( right - left ) / static_cast< double >( std::max< std::size_t >( 1, p.items.size() ) );
   std::vector< std::string > labels;
   std::vector< double > centres;
   for( std::size_t k = 0; k < p.items.size(); ++k ) {
      const double cx = left + slot * ( static_cast< double >( k ) + 0.5 );
      labels.push_back( p.items[ k ].planner );
      centres.push_back( cx );
      bar( p.items[ k ], cx, slot, y, bottom );
   }
   category_labels( svg, labels, centres, slot, bottom + 16 );
   fig.close_panel();
}

std::vector< legend_entry > planner_legend( const std::vector< std::pair< std::string, std::size_t > >& planners, bool line )
{
   std::vector< legend_entry > out;
   for( const auto& [ label, colour ] : planners ) {
      out.push_back( { label, planner_colour( colour ), line } );
   }
   return out;
}

template< typename Item >
std::vector< std::pair< std::string, std::size_t > > planners_of( const std::vector< panel< Item > >& panels )
{
   std::vector< std::pair< std::string, std::size_t > > out;
   for( const auto& p : panels ) {
      for( const auto& i : p.items ) {
         const auto e = std::make_pair( i.planner, i.colour );
         if( std::find( out.begin(), out.end(), e ) == out.end() ) {
            out.push_back( e );
         }
      }
   }
   return out;
}

}  // namespace

std::string empty_chart( const chart_frame& f, const std::string& message )
{
   figure fig( f, 1, {}, 80, message );
   fig.open_panel( 0, "" );
   fig.svg().text( fig.width() / 2, 40, fit( message, fig.width() - 20 ), { { "text-anchor", "middle" }, { "fill", muted }, { "class", "message" } } );
   fig.close_panel();
   return fig.finish();
}

std::string box_chart( const chart_frame& f, const std::vector< panel< box_item > >& panels, const std::string& y_label )
{
   std::vector< legend_entry > legend;
   bool variants = false;
   for( const auto& p : panels ) {
      for( const auto& i : p.items ) {
         variants = variants || !i.variant.empty();
      }
   }
   if( variants ) {
      legend = { { "before simplification", "#888", false }, { "after simplification", "#ccc", false } };
   }
   figure fig( f, panels.size(), legend, 220, "box plot of " + y_label );
   auto& svg = fig.svg();
   for( std::size_t pi = 0; pi < panels.size(); ++pi ) {
      const auto& items = panels[ pi ].items;
      fig.open_panel( pi, panels[ pi ].value );
      double lo = inf, hi = -inf;
      for( const auto& i : items ) {
         if( i.summary.n == 0 ) {
            continue;
         }
         lo = std::min( lo, i.summary.whisker_low );
         hi = std::max( hi, i.summary.whisker_high );
         for( double o : i.outliers ) {
            lo = std::min( lo, o );
            hi = std::max( hi, o );
         }
      }
      const double left = 62, right = fig.width() - 10, top = fig.top(), bottom = fig.height() - 40;
      const scale y = make_scale( lo, hi, bottom, top, f.log ? 1.0000001 : 0, false );
      report::detail::y_axis( svg, y, left, right, y_label, false );
      svg.element( "line", { { "x1", left }, { "x2", right }, { "y1", bottom }, { "y2", bottom }, { "stroke", "#666" } } );
      const double slot = ( right - left ) / static_cast< double >( std::max< std::size_t >( 1, items.size() ) );
      std::vector< std::string > labels;
      std::vector< double > centres;
      for( std::size_t k = 0; k < items.size(); ++k ) {
         const auto& i = items[ k ];
         const auto& s = i.summary;
         const double cx = left + slot * ( static_cast< double >( k ) + 0.5 );
         const double half = std::min( 18.0, slot * 0.3 );
         const char* colour = planner_colour( i.colour );
         labels.push_back( i.planner + ( i.variant.empty() ? "" : " (" + i.variant + ")" ) );
         centres.push_back( cx );
         if( s.n == 0 ) {
            svg.open( "g", { { "class", "box" }, { "data-planner", i.planner }, { "data-variant", i.variant }, { "data-n", 0 } } ).tooltip( i.planner + ": no values" );
            svg.text( cx, bottom - 6, "no values", { { "text-anchor", "middle" }, { "fill", muted }, { "font-style", "italic" }, { "font-size", 10 } } );
            svg.close();
            continue;
         }
         svg.open( "g", { { "class", "box" }, { "data-planner", i.planner }, { "data-variant", i.variant }, { "data-n", static_cast< int >( s.n ) }, { "data-median", report::detail::format_exact( s.median ) } } );
         svg.tooltip( i.planner + ": median " + format_number( s.median ) + ", quartiles " + format_number( s.q1 ) + " – " + format_number( s.q3 ) + ", mean " + format_number( s.mean ) + ", n=" + std::to_string( s.n ) + " of " + std::to_string( i.runs ) + " runs" );
         svg.element( "path", { { "d", path_data().move( cx, y( s.whisker_low ) ).line( cx, y( s.q1 ) ).move( cx, y( s.q3 ) ).line( cx, y( s.whisker_high ) ).move( cx - half / 2, y( s.whisker_low ) ).line( cx + half / 2, y( s.whisker_low ) ).move( cx - half / 2, y( s.whisker_high ) ).line( cx + half / 2, y( s.whisker_high ) ).str() }, { "stroke", colour }, { "stroke-width", 1.5 }, { "fill", "none" } } );
         svg.element( "rect", { { "x", cx - half }, { "y", y( s.q3 ) }, { "width", 2 * half }, { "height", std::max( 1.0, y( s.q1 ) - y( s.q3 ) ) }, { "fill", colour }, { "fill-opacity", i.variant.empty() ? 0.45 : 0.15 }, { "stroke", colour }, { "stroke-width", 1.5 } } );
         svg.element( "line", { { "x1", cx - half }, { "x2", cx + half }, { "y1", y( s.median ) }, { "y2", y( s.median ) }, { "stroke", "#111" }, { "stroke-width", 2.5 } } );
         path_data marks;
         double last = -1;
         for( double v : i.outliers ) {
            const double py = std::round( y( v ) );
            if( py != last ) {
               marks.move( cx, py ).line( cx, py );
               last = py;
            }
         }
         if( !marks.empty() ) {
            svg.element( "path", { { "class", "outliers" }, { "d", marks.str() }, { "stroke", colour }, { "stroke-width", 5 }, { "stroke-linecap", "round" }, { "stroke-opacity", 0.5 } } );
         }
         svg.close();
         if( s.n < i.runs ) {
            svg.text( cx, top + 10, "n=" + std::to_string( s.n ) + "/" + std::to_string( i.runs ), { { "text-anchor", "middle" }, { "fill", muted }, { "font-size", 10 } } );
         }
      }
      category_labels( svg, labels, centres, slot, bottom + 16 );
      fig.close_panel();
   }
   return fig.finish();
}

std::string share_chart( const chart_frame& f, const std::vector< panel< share_item > >& panels )
{
   figure fig( f, panels.size(), {}, 200, "share of runs with value true" );
   auto& svg = fig.svg();
   for( std::size_t pi = 0; pi < panels.size(); ++pi ) {
      fraction_panel( fig, pi, panels[ pi ], "runs with value true", [ & ]( const share_item& i, double cx, double slot, const scale& y, double bottom ) {
         const double share = i.values == 0 ? 0 : static_cast< double >( i.trues ) / static_cast< double >( i.values );
         svg.open( "g" ).tooltip( i.planner + ": " + format_number( share * 100, 3 ) + "% true (" + std::to_string( i.trues ) + " of " + std::to_string( i.values ) + " values, " + std::to_string( i.runs ) + " runs)" );
         svg.element( "rect", { { "class", "bar" }, { "data-planner", i.planner }, { "data-label", "true" }, { "data-share", report::detail::format_exact( share ) }, { "x", cx - slot * 0.3 }, { "y", y( share ) }, { "width", slot * 0.6 }, { "height", std::max( 0.0, bottom - y( share ) ) }, { "fill", planner_colour( i.colour ) }, { "fill-opacity", 0.85 } } );
         svg.text( cx, y( share ) - 4, i.values == 0 ? "no values" : format_number( share * 100, 3 ) + "%", { { "text-anchor", "middle" }, { "font-size", 10 } } );
         svg.close();
      } );
   }
   return fig.finish();
}

std::string stack_chart( const chart_frame& f, const std::vector< panel< stack_item > >& panels, const std::vector< category >& categories )
{
   std::vector< legend_entry > legend;
   for( const auto& c : categories ) {
      legend.push_back( { c.label, c.colour, false } );
   }
   figure fig( f, panels.size(), legend, 200, "stacked bars of " + f.attribute );
   auto& svg = fig.svg();
   for( std::size_t pi = 0; pi < panels.size(); ++pi ) {
      fraction_panel( fig, pi, panels[ pi ], "share of runs", [ & ]( const stack_item& i, double cx, double slot, const scale& y, double ) {
         std::size_t total = 0;
         for( auto c : i.counts ) {
            total += c;
         }
         double start = 0;
         for( std::size_t c = 0; c < i.counts.size() && c < categories.size() && total > 0; ++c ) {
            if( i.counts[ c ] == 0 ) {
               continue;
            }
            const double share = static_cast< double >( i.counts[ c ] ) / static_cast< double >( total );
            svg.open( "g" ).tooltip( i.planner + ": " + categories[ c ].label + " " + std::to_string( i.counts[ c ] ) + " of " + std::to_string( total ) + " runs (" + format_number( share * 100, 3 ) + "%)" );
            svg.element( "rect", { { "class", "bar" }, { "data-planner", i.planner }, { "data-label", categories[ c ].name }, { "data-value", categories[ c ].value }, { "data-count", static_cast< int >( i.counts[ c ] ) }, { "x", cx - slot * 0.3 }, { "y", y( start + share ) }, { "width", slot * 0.6 }, { "height", std::max( 0.0, y( start ) - y( start + share ) ) }, { "fill", categories[ c ].colour }, { "stroke", "#fff" }, { "stroke-width", 0.5 } } );
            svg.close();
            start += share;
         }
      } );
   }
   return fig.finish();
}

std::string cdf_chart( const chart_frame& f, const std::vector< panel< cdf_item > >& panels, const std::string& x_label )
{
   figure fig( f, panels.size(), planner_legend( planners_of( panels ), true ), 220, "cumulative distribution of " + x_label );
   auto& svg = fig.svg();
   double lo = inf, hi = -inf;
   for( const auto& p : panels ) {
      for( const auto& i : p.items ) {
         if( !i.sorted.empty() ) {
            lo = std::min( lo, i.sorted.front() );
            hi = std::max( hi, i.sorted.back() );
         }
      }
   }
   for( std::size_t pi = 0; pi < panels.size(); ++pi ) {
      fig.open_panel( pi, panels[ pi ].value );
      const double left = 62, right = fig.width() - 12, top = fig.top(), bottom = fig.height() - 40;
      const scale x = make_scale( lo, hi, left, right, f.log ? 1.0000001 : 0, false );
      const scale y = make_scale( 0, 1, bottom, top, 0, true );
      report::detail::x_axis( svg, x, top, bottom, x_label, false );
      report::detail::y_axis( svg, y, left, right, "share of runs", true );
      for( const auto& i : panels[ pi ].items ) {
         path_data d;
         double py = y( 0 );
         d.move( x.px0, py );
         const double total = static_cast< double >( std::max< std::size_t >( 1, i.total ) );
         for( std::size_t k = 0; k < i.sorted.size(); ++k ) {
            // One step per pixel column.
            if( k + 1 < i.sorted.size() && std::round( x( i.sorted[ k + 1 ] ) ) == std::round( x( i.sorted[ k ] ) ) ) {
               continue;
            }
            const double nx = x( i.sorted[ k ] );
            const double ny = y( static_cast< double >( k + 1 ) / total );
            d.line( nx, py ).line( nx, ny );
            py = ny;
         }
         d.line( x.px1, py );
         svg.open( "g" ).tooltip( i.planner + ": " + std::to_string( i.sorted.size() ) + " values of " + std::to_string( i.total ) + " runs" );
         svg.element( "path", { { "class", "cdf" }, { "data-planner", i.planner }, { "data-n", static_cast< int >( i.sorted.size() ) }, { "d", d.str() }, { "stroke", planner_colour( i.colour ) }, { "stroke-width", 2 }, { "fill", "none" } } );
         svg.close();
      }
      fig.close_panel();
   }
   return fig.finish();
}

std::string progress_chart( const chart_frame& f, const std::vector< panel< progress_item > >& panels, const std::string& y_label, double bin_width, double opacity )
{
   figure fig( f, panels.size(), planner_legend( planners_of( panels ), true ), 300, y_label + " over time" );
   auto& svg = fig.svg();
   double t_hi = 0, y_lo = inf, y_hi = -inf;
   std::size_t c_hi = 1;
   for( const auto& p : panels ) {
      for( const auto& i : p.items ) {
         for( std::size_t k = 0; k < i.time.size(); ++k ) {
            t_hi = std::max( t_hi, i.time[ k ] + bin_width / 2 );
            c_hi = std::max( c_hi, i.measurements[ k ] );
            if( std::isfinite( i.mean[ k ] ) ) {
               y_lo = std::min( { y_lo, i.mean[ k ], std::isfinite( i.low[ k ] ) ? i.low[ k ] : i.mean[ k ] } );
               y_hi = std::max( { y_hi, i.mean[ k ], std::isfinite( i.high[ k ] ) ? i.high[ k ] : i.mean[ k ] } );
            }
         }
         for( double v : i.point_value ) {
            y_lo = std::min( y_lo, v );
            y_hi = std::max( y_hi, v );
         }
      }
   }
   for( std::size_t pi = 0; pi < panels.size(); ++pi ) {
      fig.open_panel( pi, panels[ pi ].value );
      const double left = 62, right = fig.width() - 12, top = fig.top();
      const double split = top + ( fig.height() - top ) * 0.62;
      const double bottom = fig.height() - 40;
      const scale x = make_scale( 0, t_hi, left, right, 0, true );
      const scale y = make_scale( y_lo, y_hi, split - 24, top, f.log ? 1.0000001 : 0, false );
      const scale yc = make_scale( 0, static_cast< double >( c_hi ), bottom, split + 8, 0, true );
      report::detail::x_axis( svg, x, split + 8, bottom, "time (s)", false );
      report::detail::y_axis( svg, y, left, right, y_label, false );
      svg.open( "g", { { "class", "counts" } } );
      report::detail::y_axis( svg, yc, left, right, "measurements", false );
      svg.close();
      const auto& items = panels[ pi ].items;
      for( std::size_t n = 0; n < items.size(); ++n ) {
         const auto& i = items[ n ];
         const char* colour = planner_colour( i.colour );
         svg.open( "g", { { "class", "series" }, { "data-planner", i.planner } } ).tooltip( i.planner );
         if( !i.point_time.empty() ) {
            svg.open( "g", { { "class", "points" }, { "fill", colour }, { "fill-opacity", opacity } } );
            for( std::size_t k = 0; k < i.point_time.size(); ++k ) {
               svg.element( "circle", { { "class", "point" }, { "cx", x( i.point_time[ k ] ) }, { "cy", y( i.point_value[ k ] ) }, { "r", 1.6 } } );
            }
            svg.close();
         }
         // Band and mean, broken where a bin has no data.
         std::size_t k = 0;
         while( k < i.time.size() ) {
            if( !std::isfinite( i.mean[ k ] ) ) {
               ++k;
               continue;
            }
            std::size_t j = k;
            while( j < i.time.size() && std::isfinite( i.mean[ j ] ) ) {
               ++j;
            }
            path_data band, mean;
            for( std::size_t m = k; m < j; ++m ) {
               const double h = std::isfinite( i.high[ m ] ) ? i.high[ m ] : i.mean[ m ];
               m == k ? band.move( x( i.time[ m ] ), y( h ) ) : band.line( x( i.time[ m ] ), y( h ) );
               m == k ? mean.move( x( i.time[ m ] ), y( i.mean[ m ] ) ) : mean.line( x( i.time[ m ] ), y( i.mean[ m ] ) );
            }
            for( std::size_t m = j; m-- > k; ) {
               band.line( x( i.time[ m ] ), y( std::isfinite( i.low[ m ] ) ? i.low[ m ] : i.mean[ m ] ) );
            }
            svg.element( "path", { { "class", "band" }, { "data-planner", i.planner }, { "d", band.close().str() }, { "fill", colour }, { "fill-opacity", 0.18 }, { "stroke", "none" } } );
            svg.element( "path", { { "class", "mean" }, { "data-planner", i.planner }, { "d", j - k == 1 ? path_data().move( x( i.time[ k ] ) - 2, y( i.mean[ k ] ) ).line( x( i.time[ k ] ) + 2, y( i.mean[ k ] ) ).str() : mean.str() }, { "stroke", colour }, { "stroke-width", 2 }, { "fill", "none" } } );
            k = j;
         }
         // Measurements per interval: one thin bar per planner in each bin.
         const double bar = ( x( bin_width ) - x( 0 ) ) / static_cast< double >( std::max< std::size_t >( 1, items.size() ) );
         for( std::size_t m = 0; m < i.time.size(); ++m ) {
            if( i.measurements[ m ] == 0 ) {
               continue;
            }
            const double bx = x( i.time[ m ] - bin_width / 2 ) + bar * static_cast< double >( n );
            svg.element( "rect", { { "class", "count" }, { "data-planner", i.planner }, { "data-count", static_cast< int >( i.measurements[ m ] ) }, { "x", bx }, { "y", yc( static_cast< double >( i.measurements[ m ] ) ) }, { "width", std::max( 0.5, bar ) }, { "height", std::max( 0.0, bottom - yc( static_cast< double >( i.measurements[ m ] ) ) ) }, { "fill", colour } } );
         }
         svg.close();
      }
      fig.close_panel();
   }
   return fig.finish();
}

std::string regression_chart( const chart_frame& f, const std::vector< panel< regression_item > >& panels, const std::vector< std::string >& versions, const std::string& y_label, bool percent )
{
   const auto planners = planners_of( panels );
   figure fig( f, panels.size(), planner_legend( planners, false ), 220, "mean " + y_label + " per version" );
   auto& svg = fig.svg();
   for( std::size_t pi = 0; pi < panels.size(); ++pi ) {
      const auto& items = panels[ pi ].items;
      fig.open_panel( pi, panels[ pi ].value );
      double lo = 0, hi = percent ? 1 : 0;
      for( const auto& i : items ) {
         const double hw = std::isfinite( i.value.half_width ) ? i.value.half_width : 0;
         if( i.value.n > 0 ) {
            lo = std::min( lo, i.value.mean - hw );
            hi = std::max( hi, i.value.mean + hw );
         }
      }
      const double left = 62, right = fig.width() - 10, top = fig.top(), bottom = fig.height() - 40;
      const scale y = make_scale( lo, hi, bottom, top, 0, true );
      report::detail::y_axis( svg, y, left, right, y_label, percent );
      const double group = ( right - left ) / static_cast< double >( std::max< std::size_t >( 1, versions.size() ) );
      const double bar = group * 0.8 / static_cast< double >( std::max< std::size_t >( 1, planners.size() ) );
      std::vector< double > centres;
      for( std::size_t v = 0; v < versions.size(); ++v ) {
         centres.push_back( left + group * ( static_cast< double >( v ) + 0.5 ) );
      }
      for( const auto& i : items ) {
         const auto v = static_cast< std::size_t >( std::find( versions.begin(), versions.end(), i.version ) - versions.begin() );
         const auto p = static_cast< std::size_t >( std::find( planners.begin(), planners.end(), std::make_pair( i.planner, i.colour ) ) - planners.begin() );
         if( v >= versions.size() || i.value.n == 0 ) {
            continue;
         }
         const double bx = left + group * static_cast< double >( v ) + group * 0.1 + bar * static_cast< double >( p );
         const double y0 = y( 0 ), ym = y( i.value.mean );
         const auto show = [ & ]( double value ) { return percent ? format_number( value * 100, 3 ) + "%" : format_number( value ); };
         svg.open( "g" ).tooltip( i.planner + ", " + i.version + ": mean " + show( i.value.mean ) + ( std::isfinite( i.value.half_width ) ? " ± " + show( i.value.half_width ) + " (95% CI, Student t)" : " (one run: no interval)" ) + ", n=" + std::to_string( i.value.n ) );
         svg.element( "rect", { { "class", "bar" }, { "data-version", i.version }, { "data-planner", i.planner }, { "data-mean", report::detail::format_exact( i.value.mean ) }, { "x", bx + 1 }, { "y", std::min( y0, ym ) }, { "width", std::max( 1.0, bar - 2 ) }, { "height", std::abs( y0 - ym ) }, { "fill", planner_colour( i.colour ) }, { "fill-opacity", 0.8 } } );
         if( std::isfinite( i.value.half_width ) ) {
            const double cx = bx + bar / 2, ya = y( i.value.mean - i.value.half_width ), yb = y( i.value.mean + i.value.half_width );
            const double cap = std::min( 5.0, bar / 3 );
            svg.element( "line", { { "class", "ci" }, { "x1", cx }, { "x2", cx }, { "y1", ya }, { "y2", yb }, { "stroke", "#111" }, { "stroke-width", 1.2 } } );
            svg.element( "path", { { "d", path_data().move( cx - cap, ya ).line( cx + cap, ya ).move( cx - cap, yb ).line( cx + cap, yb ).str() }, { "stroke", "#111" }, { "stroke-width", 1.2 } } );
         }
         svg.close();
      }
      svg.element( "line", { { "x1", left }, { "x2", right }, { "y1", y( 0 ) }, { "y2", y( 0 ) }, { "stroke", "#666" } } );
      category_labels( svg, versions, centres, group, bottom + 16 );
      fig.close_panel();
   }
   return fig.finish();
}

}  // namespace benchlog::serve::detail
