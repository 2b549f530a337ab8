// The report's building blocks: statistics, escaping, number formatting, SVG, downloads.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "downloads.hpp"
#include "plots.hpp"
#include "statistics.hpp"
#include "svg.hpp"
#include "text.hpp"

namespace benchlog::report::detail {
namespace {

TEST( ReportStatistics, QuantilesInterpolateLikeR )
{
   // R: quantile(c(1, 2, 3, 4), c(.25, .5, .75)) = 1.75 2.5 3.25 (type 7).
   const std::vector< double > four = { 1, 2, 3, 4 };
   EXPECT_DOUBLE_EQ( quantile_sorted( four, 0.25 ), 1.75 );
   EXPECT_DOUBLE_EQ( quantile_sorted( four, 0.5 ), 2.5 );
   EXPECT_DOUBLE_EQ( quantile_sorted( four, 0.75 ), 3.25 );
   EXPECT_DOUBLE_EQ( quantile_sorted( four, 0 ), 1 );
   EXPECT_DOUBLE_EQ( quantile_sorted( four, 1 ), 4 );
   EXPECT_DOUBLE_EQ( quantile_sorted( { 7 }, 0.25 ), 7 );
   EXPECT_TRUE( std::isnan( quantile_sorted( {}, 0.5 ) ) );
}

TEST( ReportStatistics, BoxSummaryAndTukeyWhiskers )
{
   std::vector< double > values = { 10, 1, 2, 3, 4, 5, 100 };
   const box_summary s = summarise( values );
   EXPECT_EQ( s.n, 7u );
   EXPECT_DOUBLE_EQ( s.median, 4 );
   EXPECT_DOUBLE_EQ( s.q1, 2.5 );
   EXPECT_DOUBLE_EQ( s.q3, 7.5 );
   EXPECT_DOUBLE_EQ( s.whisker_low, 1 );
   EXPECT_DOUBLE_EQ( s.whisker_high, 10 ) << "100 is beyond q3 + 1.5 IQR = 15";
   EXPECT_DOUBLE_EQ( s.max, 100 );
   std::vector< double > none;
   EXPECT_EQ( summarise( none ).n, 0u );
}

TEST( ReportStatistics, StudentTIntervals )
{
   EXPECT_NEAR( t_quantile_975( 1 ), 12.7062, 1e-4 );
   EXPECT_NEAR( t_quantile_975( 10 ), 2.228139, 1e-6 );
   EXPECT_NEAR( t_quantile_975( 30 ), 2.042272, 1e-6 );
   EXPECT_NEAR( t_quantile_975( 31 ), 2.039513, 1e-5 );
   EXPECT_NEAR( t_quantile_975( 100 ), 1.983972, 1e-5 );
   EXPECT_NEAR( t_quantile_975( 100000 ), 1.959988, 1e-5 );
   // R: t.test(c(1, 2, 3, 4))$conf.int = 0.4457397 4.5542603.
   const mean_interval m = mean_with_interval( { 1, 2, 3, 4 } );
   EXPECT_DOUBLE_EQ( m.mean, 2.5 );
   EXPECT_NEAR( m.half_width, 2.0542603, 1e-6 );
   EXPECT_TRUE( std::isnan( mean_with_interval( { 5 } ).half_width ) );
}

TEST( ReportStatistics, UnusableValues )
{
   EXPECT_TRUE( is_usable( 0 ) );
   EXPECT_TRUE( is_usable( -1e300 ) );
   EXPECT_FALSE( is_usable( std::numeric_limits< double >::quiet_NaN() ) );
   EXPECT_FALSE( is_usable( std::numeric_limits< double >::infinity() ) );
   EXPECT_FALSE( is_usable( 1.79769e+308 ) ) << "MoveIt's stand-in for non-finite";
   EXPECT_FALSE( is_usable( std::numeric_limits< double >::max() ) );
}

TEST( ReportText, EscapeMakesAnyBytesSafe )
{
   EXPECT_EQ( escape( "<a href=\"x\">'&'</a>" ), "&lt;a href=&quot;x&quot;&gt;&#39;&amp;&#39;&lt;/a&gt;" );
   EXPECT_EQ( escape( std::string( "a\0b", 3 ) ), "a\xEF\xBF\xBD" "b" );
   EXPECT_EQ( escape( "\x1B[31m" ), "\xEF\xBF\xBD[31m" );
   EXPECT_EQ( escape( "caf\xC3\xA9 \xE2\x9C\x93" ), "caf\xC3\xA9 \xE2\x9C\x93" ) << "valid UTF-8 is kept";
   EXPECT_EQ( escape( "\xFF\xC3" ), "\xEF\xBF\xBD\xEF\xBF\xBD" ) << "invalid and truncated sequences";
   EXPECT_EQ( escape( "\xC0\xAF" ), "\xEF\xBF\xBD\xEF\xBF\xBD" ) << "overlong form";
   EXPECT_EQ( escape( "\xED\xA0\x80" ), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD" ) << "surrogate";
   EXPECT_EQ( escape( "tab\tnew\nline" ), "tab\tnew\nline" );
}

TEST( ReportText, TruncateCountsCodePoints )
{
   EXPECT_EQ( truncate( "abcdef", 10 ), "abcdef" );
   EXPECT_EQ( truncate( "abcdef", 4 ), "abc\xE2\x80\xA6" );
   EXPECT_EQ( truncate( "\xC3\xA9\xC3\xA9\xC3\xA9", 2 ), "\xC3\xA9\xE2\x80\xA6" );
   EXPECT_EQ( display_length( "\xC3\xA9x" ), 2u );
}

TEST( ReportText, NumbersAndNames )
{
   EXPECT_EQ( format_number( 0.000193 ), "0.000193" );
   EXPECT_EQ( format_number( 2.4543 ), "2.454" );
   EXPECT_EQ( format_number( 100 ), "100" );
   EXPECT_EQ( format_number( 12345678 ), "1.235e+07" );
   EXPECT_EQ( format_number( 0.30000000000000004, 3 ), "0.3" );
   EXPECT_EQ( format_number( -2.5 ), "-2.5" );
   EXPECT_EQ( format_number( std::numeric_limits< double >::quiet_NaN() ), "nan" );
   EXPECT_EQ( format_exact( 0.1 ), "0.10000000000000001" );
   EXPECT_EQ( planner_label( "geometric_RRTConnect" ), "RRTConnect" );
   EXPECT_EQ( planner_label( "control_KPIECE1" ), "KPIECE1" );
   EXPECT_EQ( planner_label( "RRTConnect (ompl)" ), "RRTConnect (ompl)" );
   EXPECT_EQ( planner_label( "geometric_" ), "geometric_" );
   EXPECT_EQ( attribute_label( "simplified_solution_length" ), "simplified solution length" );
   EXPECT_EQ( attribute_unit( "time" ), "s" );
   EXPECT_EQ( attribute_unit( "simplification_time" ), "s" );
   EXPECT_EQ( attribute_unit( "memory" ), "MB" );
   EXPECT_EQ( attribute_unit( "solution_length" ), "" );
   EXPECT_EQ( attribute_unit( "timeout_count" ), "" );
}

TEST( ReportSvg, WriterEscapesAndCloses )
{
   svg_writer svg( 100, 50, "a <b> \"c\"" );
   svg.open( "g", { { "class", "x" } } ).tooltip( "</title><script>" );
   svg.element( "rect", { { "x", 1.005 }, { "y", -0.001 }, { "width", 10.0 }, { "height", 3 } } );
   svg.text( 5, 6, "R&D <planner>" );
   const std::string out = svg.finish();
   EXPECT_EQ( out, "<svg xmlns=\"http://www.w3.org/2000/svg\" role=\"img\" width=\"100\" height=\"50\" viewBox=\"0 0 100 50\" aria-label=\"a &lt;b&gt; &quot;c&quot;\">"
                   "<g class=\"x\"><title>&lt;/title&gt;&lt;script&gt;</title><rect x=\"1\" y=\"0\" width=\"10\" height=\"3\"/>"
                   "<text x=\"5\" y=\"6\">R&amp;D &lt;planner&gt;</text></g></svg>" );
   EXPECT_EQ( coordinate( 12.345 ), "12.35" );
   EXPECT_EQ( coordinate( std::numeric_limits< double >::infinity() ), "0" );
}

TEST( ReportPlots, SizeDoesNotGrowWithRuns )
{
   // A million values: the box plot draws at most one outlier mark per pixel and
   // the ECDF one step per pixel column.
   std::vector< double > values;
   for( int i = 0; i < 1000000; ++i ) {
      values.push_back( std::pow( 1.00002, i ) );
   }
   box_row row;
   row.label = "many";
   row.runs = values.size();
   std::vector< double > copy = values;
   row.summary = summarise( copy );
   for( double v : copy ) {
      if( v < row.summary.whisker_low || v > row.summary.whisker_high ) {
         row.outliers.push_back( v );
      }
   }
   ASSERT_GT( row.outliers.size(), 1000u );
   const chart box = box_plot( { row }, "x" );
   EXPECT_LT( box.svg.size(), 20000u );
   EXPECT_LT( box.csv.size(), 20000u ) << "an outlier row per mark drawn, not per value";
   line_series ecdf;
   ecdf.label = "many";
   ecdf.ecdf_values = copy;
   ecdf.ecdf_total = copy.size() * 2;
   line_chart_options o;
   o.x_min = std::numeric_limits< double >::quiet_NaN();
   o.x_max = std::numeric_limits< double >::quiet_NaN();
   o.x_column = "x";
   const chart steps = line_chart( { ecdf }, o );
   EXPECT_LT( steps.svg.size(), 30000u );
   EXPECT_LT( steps.csv.size(), 60000u ) << "a row per step drawn";
   EXPECT_EQ( steps.csv.substr( 0, steps.csv.find( '\n' ) ), "planner,x,share of runs" );
   // The last step is at the largest value, half of the runs (ecdf_total is twice the values).
   EXPECT_EQ( steps.csv.substr( steps.csv.rfind( '\n', steps.csv.size() - 2 ) + 1 ), "many," + csv_number( copy.back() ) + ",0.5\n" );
}

TEST( ReportDownloads, CsvCellsDataUrisAndFileNames )
{
   EXPECT_EQ( csv_cell( "RRT" ), "RRT" );
   EXPECT_EQ( csv_cell( "a,b" ), "\"a,b\"" );
   EXPECT_EQ( csv_cell( "say \"hi\"\n" ), "\"say \"\"hi\"\"\n\"" );
   EXPECT_EQ( csv_cell( "=1+2" ), "'=1+2" );
   EXPECT_EQ( csv_cell( "@SUM(A1)" ), "'@SUM(A1)" );
   EXPECT_EQ( csv_cell( "+cmd" ), "'+cmd" );
   EXPECT_EQ( csv_cell( "-1.5e-3" ), "-1.5e-3" ) << "a number stays a number";
   EXPECT_EQ( csv_cell( "-" ), "'-" );
   EXPECT_EQ( csv_cell( std::string( "\0=", 2 ) ), std::string( "\0=", 2 ) ) << "a NUL is not a formula sign";
   EXPECT_EQ( csv_row( { "a", "", "=b,c" } ), "a,,\"'=b,c\"\n" );

   const std::string any = std::string( "<svg a=\"1\">&#% \t\n'\xc3\xa9" ) + '\0' + "\xff";
   const std::string uri = data_uri( "text/csv", any );
   EXPECT_EQ( uri, "data:text/csv,%3Csvg%20a=%221%22%3E%26%23%25%20%09%0A'%C3%A9%00%FF" );
   EXPECT_EQ( uri.find_first_of( " \"<>&#" ), std::string::npos );

   EXPECT_EQ( file_name_part( "wall 2d" ), "wall_2d" );
   EXPECT_EQ( file_name_part( "../../etc/passwd" ), "_.._etc_passwd" ) << "no /, no leading dot";
   EXPECT_EQ( file_name_part( "<script>" ), "_script_" );
   EXPECT_EQ( file_name_part( "" ), "_" );
   EXPECT_EQ( file_name_part( std::string( 500, 'a' ) ).size(), 60u );
}

TEST( ReportDownloads, StandaloneSvgHasItsFontStylesAndTitle )
{
   svg_writer w( 100, 50, "label" );
   w.text( 1, 2, "it's <b>" );
   const std::string inline_svg = w.finish();
   const std::string svg = standalone_svg( inline_svg, "<t> & \"u\"" );
   EXPECT_EQ( svg.rfind( "<?xml version='1.0' encoding='UTF-8'?>\n<svg font-family='DejaVu Sans, Liberation Sans, Arial, sans-serif' font-size='12' xmlns='http://www.w3.org/2000/svg'", 0 ), 0u ) << svg;
   EXPECT_NE( svg.find( "<title>&lt;t&gt; &amp; &quot;u&quot;</title><style>svg .axis text" ), std::string::npos ) << svg;
   EXPECT_NE( svg.find( "it&#39;s &lt;b&gt;" ), std::string::npos ) << svg;
   EXPECT_EQ( svg.find( '"' ), std::string::npos ) << "attributes in '";
   const std::string both = stack_svgs( { inline_svg, inline_svg } );
   EXPECT_EQ( both.rfind( "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"100\" viewBox=\"0 0 100 100\"><svg y=\"0\" xmlns", 0 ), 0u ) << both;
   EXPECT_NE( both.find( "<svg y=\"50\" xmlns" ), std::string::npos ) << both;
}

TEST( ReportPlots, PaletteIsFixed )
{
   EXPECT_STREQ( planner_colour( 0 ), "#0072B2" );
   EXPECT_STREQ( planner_colour( palette_size() ), planner_colour( 0 ) );
}

TEST( ReportPlots, AxisTickLabelsDoNotOverlap )
{
   // Small times on a linear axis ("5e-05 0.0001 0.00015" overlapped at 440 px) and
   // a log axis of two decades with its 2s and 5s: adjacent labels leave room.
   for( const auto& [ lo, hi ] : std::vector< std::pair< double, double > >{ { 5e-5, 1.6e-4 }, { 1e-3, 0.2 }, { 0.013, 0.0141 }, { 12345, 98765 } } ) {
      line_series s;
      s.label = "a";
      for( double v : { lo, ( lo + hi ) / 2, hi } ) {
         s.ecdf_values.push_back( v );
      }
      s.ecdf_total = 3;
      line_chart_options o;
      o.x_label = "time (s)";
      o.y_label = "solved";
      o.y_percent = true;
      o.x_allow_log = true;
      o.width = 440;
      o.height = 240;
      const std::string svg = line_chart( { s }, o ).svg;
      // The x axis's labels: <text x="..." y="..." text-anchor="middle">label</text> in its group.
      std::vector< std::pair< double, std::string > > labels;
      const std::string axis = svg.substr( svg.find( "<g class=\"axis\">" ) );
      std::size_t at = 0;
      while( ( at = axis.find( "<text x=\"", at ) ) != std::string::npos && axis.compare( at, 6, "<text " ) == 0 ) {
         const double x = std::strtod( axis.c_str() + at + 9, nullptr );
         const std::size_t open = axis.find( '>', at ) + 1;
         const std::size_t close = axis.find( "</text>", open );
         const std::string text = axis.substr( open, close - open );
         if( axis.find( "text-anchor=\"middle\"", at ) < open && axis.find( "axis-label", at ) > open ) {
            labels.emplace_back( x, text );
         }
         at = close;
         if( axis.compare( close + 7, 4, "</g>" ) == 0 ) {
            break;
         }
      }
      ASSERT_GE( labels.size(), 2u ) << svg;
      for( std::size_t i = 1; i < labels.size(); ++i ) {
         const double room = labels[ i ].first - labels[ i - 1 ].first;
         EXPECT_GE( room, 3.5 * static_cast< double >( labels[ i ].second.size() + labels[ i - 1 ].second.size() ) ) << labels[ i - 1 ].second << " " << labels[ i ].second << " [" << lo << ", " << hi << "]";
      }
   }
}

}  // namespace
}  // namespace benchlog::report::detail
