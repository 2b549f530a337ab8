// The three outputs of a comparison: an aligned text table, Markdown for a
// pull-request comment, JSON (spec/compare.schema.json).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "benchlog/compare.hpp"

namespace benchlog::compare {

namespace {

std::string number( double v, int digits = 3 )
{
   if( std::isnan( v ) ) {
      return "-";
   }
   if( std::isinf( v ) ) {
      return v > 0 ? "inf" : "-inf";
   }
   char buffer[ 64 ];
   std::snprintf( buffer, sizeof buffer, "%.*g", digits, v );
   return buffer;
}

std::string percent( double fraction, bool sign = false )
{
   if( std::isnan( fraction ) ) {
      return "-";
   }
   if( std::isinf( fraction ) ) {
      return fraction > 0 ? "beyond the limit" : "from beyond the limit";
   }
   char buffer[ 64 ];
   std::snprintf( buffer, sizeof buffer, sign ? "%+.1f%%" : "%.1f%%", 100 * fraction );
   return buffer;
}

std::string points( double fraction )
{
   char buffer[ 64 ];
   std::snprintf( buffer, sizeof buffer, "%+.1f pt", 100 * fraction );
   return buffer;
}

std::string p_text( double p )
{
   char buffer[ 64 ];
   if( p < 1e-4 ) {
      std::snprintf( buffer, sizeof buffer, "%.1e", p );
   }
   else {
      std::snprintf( buffer, sizeof buffer, "%.4f", p );
   }
   return buffer;
}

std::string ci( const interval& i, double scale = 1, const char* unit = "" )
{
   if( std::isnan( i.low ) && std::isnan( i.high ) ) {
      return "";
   }
   return " [" + number( i.low * scale ) + ", " + ( std::isnan( i.high ) ? std::string( "not reached" ) : number( i.high * scale ) ) + unit + "]";
}

std::string value_cell( const attribute_comparison& a, bool candidate )
{
   const double v = candidate ? a.candidate : a.baseline;
   const interval& i = candidate ? a.candidate_ci : a.baseline_ci;
   switch( a.kind ) {
      case test_kind::rate:
         return percent( v ) + ci( i, 100 );
      case test_kind::time:
         return ( std::isnan( v ) ? std::string( "not reached" ) : number( v ) + " s" ) + ci( i );
      case test_kind::numeric:
         break;
   }
   return number( v );
}

std::string change_cell( const attribute_comparison& a )
{
   switch( a.kind ) {
      case test_kind::rate:
         return points( a.change ) + ci( a.change_ci, 100 );
      case test_kind::time:
         return percent( a.change, true ) + ( std::isnan( a.shift ) ? "" : ", HR " + number( a.shift ) + ci( a.shift_ci ) );
      case test_kind::numeric:
         break;
   }
   return percent( a.change, true ) + ", shift " + number( a.shift ) + ci( a.shift_ci ) + ", delta " + number( a.cliffs_delta, 2 );
}

std::string detectable( const attribute_comparison& a )
{
   if( std::isinf( a.minimum_detectable ) || std::isnan( a.minimum_detectable ) ) {
      return "no change these runs could detect";
   }
   return a.kind == test_kind::rate ? "could detect a " + number( 100 * a.minimum_detectable, 2 ) + " pt change" : "could detect " + percent( a.minimum_detectable, true );
}

std::string verdict_cell( const attribute_comparison& a, double power )
{
   std::string v = verdict_name( a.outcome );
   if( a.outcome == verdict::regression || a.outcome == verdict::improvement ) {
      for( char& c : v ) {
         c = static_cast< char >( c - 'a' + 'A' );
      }
   }
   if( a.outcome == verdict::no_change ) {
      v += " (" + detectable( a ) + " at " + number( 100 * power, 2 ) + "% power)";
   }
   return v;
}

std::string compact_value( const attribute_comparison& a, bool candidate )
{
   const double v = candidate ? a.candidate : a.baseline;
   switch( a.kind ) {
      case test_kind::rate:
         return percent( v );
      case test_kind::time:
         return std::isnan( v ) ? std::string( "not reached" ) : number( v ) + " s";
      case test_kind::numeric:
         break;
   }
   return number( v );
}

std::string compact_change( const attribute_comparison& a )
{
   if( a.kind == test_kind::rate ) {
      return points( a.change );
   }
   if( std::isinf( a.change ) ) {
      return a.change > 0 ? "beyond limit" : "from beyond";
   }
   return percent( a.change, true );
}

std::string compact_verdict( const attribute_comparison& a )
{
   std::string v = verdict_name( a.outcome );
   if( a.outcome == verdict::regression || a.outcome == verdict::improvement ) {
      for( char& c : v ) {
         c = static_cast< char >( c - 'a' + 'A' );
      }
   }
   return v;
}

// Words of `text` in lines of at most `width` columns, the first after `first`,
// the others after `rest` (a word longer than a line is cut).
std::string wrapped( const std::string& text, const std::string& first, const std::string& rest, std::size_t width = 100 )
{
   std::string out;
   std::string line = first;
   bool empty = true;
   std::size_t start = 0;
   while( start < text.size() ) {
      std::size_t end = text.find( ' ', start );
      if( end == std::string::npos ) {
         end = text.size();
      }
      std::string word = text.substr( start, end - start );
      start = end + 1;
      if( word.empty() ) {
         continue;
      }
      if( !empty && line.size() + 1 + word.size() > width ) {
         out += line + '\n';
         line = rest;
         empty = true;
      }
      while( empty && line.size() + word.size() > width && width > line.size() + 1 ) {
         const std::size_t room = width - line.size();
         out += line + word.substr( 0, room ) + '\n';
         word.erase( 0, room );
         line = rest;
      }
      line += ( empty ? "" : " " ) + word;
      empty = false;
   }
   return out + line + '\n';
}

}  // namespace

std::string group_title( const group_comparison& g )
{
   std::string planner = g.baseline_planner == g.candidate_planner ? g.baseline_planner : g.baseline_planner + " -> " + g.candidate_planner;
   return g.experiment + " / " + planner;
}

namespace {

const char* correction_name( correction c )
{
   return c == correction::holm ? "Holm" : c == correction::bh ? "Benjamini-Hochberg" : "no correction";
}

}  // namespace

std::string summary_text( const result& r )
{
   std::string s = r.regression() ? "REGRESSION: " : r.nothing_compared.empty() ? "No regression: " : "NOTHING TESTED: ";
   s += std::to_string( r.regressions ) + " regression" + ( r.regressions == 1 ? "" : "s" ) + ", " + std::to_string( r.improvements ) + " improvement" + ( r.improvements == 1 ? "" : "s" ) + " in " +
        std::to_string( r.tests ) + " tests (" + correction_name( r.used.adjust ) + ", alpha " + number( r.used.alpha ) + ")";
   return s;
}

namespace {

std::vector< std::string > finding_lines( const result& r )
{
   std::vector< std::string > out;
   for( const auto& g : r.groups ) {
      for( const auto& a : g.attributes ) {
         if( a.outcome == verdict::regression || a.outcome == verdict::improvement ) {
            out.push_back( std::string( a.outcome == verdict::regression ? "regression" : "improvement" ) + ": " + group_title( g ) + ": " + a.attribute + " " + value_cell( a, false ) + " -> " +
                           value_cell( a, true ) + ", change " + change_cell( a ) + ", " + a.test + " p = " + p_text( a.p ) + " (adjusted " + p_text( a.p_adjusted ) + ")" );
         }
      }
   }
   return out;
}

}  // namespace

std::vector< std::vector< std::string > > table_cells( const group_comparison& g, double power )
{
   std::vector< std::vector< std::string > > rows;
   for( const auto& a : g.attributes ) {
      rows.push_back( { a.attribute, std::to_string( a.n_baseline ) + " / " + std::to_string( a.n_candidate ), value_cell( a, false ), value_cell( a, true ), change_cell( a ),
                        p_text( a.p ) + ( a.in_family ? " (" + p_text( a.p_adjusted ) + ")" : "" ), verdict_cell( a, power ) } );
   }
   return rows;
}

const std::vector< std::string >& table_header()
{
   static const std::vector< std::string > header = { "attribute", "n", "baseline", "candidate", "change", "p (adjusted)", "verdict" };
   return header;
}

namespace {

const std::vector< std::string >& headers = table_header();

std::string needed_line( const attribute_comparison& a )
{
   std::string s;
   for( const auto& n : a.needed ) {
      s += ( s.empty() ? "" : ", " ) + number( 100 * n.change, 2 ) + "%: " + ( n.runs == 0 ? std::string( "-" ) : std::to_string( n.runs ) );
   }
   return s;
}

}  // namespace

void write_text( const result& r, std::ostream& out, bool colour, bool show_runs_needed, bool wide )
{
   const char* red = colour ? "\x1b[1;31m" : "";
   const char* green = colour ? "\x1b[32m" : "";
   const char* yellow = colour ? "\x1b[33m" : "";
   const char* bold = colour ? "\x1b[1m" : "";
   const char* reset = colour ? "\x1b[0m" : "";
   // 100 columns unless --wide: the compact table, every other line wrapped.
   const std::size_t width = wide ? std::string::npos : 100;
   const auto print = [ & ]( const std::string& text, const std::string& first, const std::string& rest ) { out << ( wide ? first + text + '\n' : wrapped( text, first, rest, width ) ); };
   const auto bolded = [ & ]( const std::string& text, const std::string& first ) {
      const std::string lines = wide ? first + text + '\n' : wrapped( text, first, first + "  ", width );
      out << bold << lines.substr( 0, lines.size() - 1 ) << reset << '\n';
   };
   bolded( r.baseline_label + " -> " + r.candidate_label, "" );
   for( const auto& w : r.warnings ) {
      print( "warning: " + w, "", "  " );
   }
   for( const auto& n : r.notes ) {
      print( "note: " + n, "", "  " );
   }
   static const std::vector< std::string > compact_header = { "attribute", "baseline", "candidate", "change", "verdict" };
   const auto& header = wide ? headers : compact_header;
   for( const auto& g : r.groups ) {
      out << '\n';
      bolded( group_title( g ) + " (" + std::to_string( g.baseline_runs ) + " vs " + std::to_string( g.candidate_runs ) + " runs)", "" );
      for( const auto& n : g.notes ) {
         print( "note: " + n, "  ", "    " );
      }
      std::vector< std::vector< std::string > > rows;
      if( wide ) {
         rows = table_cells( g, r.used.power );
      }
      else {
         for( const auto& a : g.attributes ) {
            rows.push_back( { a.attribute, compact_value( a, false ), compact_value( a, true ), compact_change( a ), compact_verdict( a ) } );
         }
      }
      std::vector< std::size_t > w( header.size() );
      for( std::size_t c = 0; c < header.size(); ++c ) {
         w[ c ] = header[ c ].size();
         for( const auto& row : rows ) {
            w[ c ] = std::max( w[ c ], row[ c ].size() );
         }
      }
      if( !wide ) {
         // Long attribute names are cut to keep the table within the width.
         std::size_t total = 2;
         for( std::size_t c = 0; c < w.size(); ++c ) {
            total += w[ c ] + ( c + 1 < w.size() ? 2 : 0 );
         }
         if( total > width && w[ 0 ] > 12 ) {
            w[ 0 ] = std::max< std::size_t >( 12, w[ 0 ] - ( total - width ) );
            for( auto& row : rows ) {
               if( row[ 0 ].size() > w[ 0 ] ) {
                  row[ 0 ] = row[ 0 ].substr( 0, w[ 0 ] - 3 ) + "...";
               }
            }
         }
      }
      const auto line = [ & ]( const std::vector< std::string >& cells, const char* on ) {
         out << "  ";
         for( std::size_t c = 0; c < cells.size(); ++c ) {
            if( c + 1 == cells.size() ) {
               out << on << cells[ c ] << ( *on ? reset : "" );
            }
            else {
               out << cells[ c ] << std::string( w[ c ] - std::min( w[ c ], cells[ c ].size() ) + 2, ' ' );
            }
         }
         out << '\n';
      };
      line( header, "" );
      for( std::size_t i = 0; i < rows.size(); ++i ) {
         const auto v = g.attributes[ i ].outcome;
         line( rows[ i ], v == verdict::regression ? red : v == verdict::improvement ? green : v == verdict::not_enough_runs ? yellow : "" );
      }
      for( const auto& a : g.attributes ) {
         for( const auto& n : a.notes ) {
            print( "note: " + a.attribute + ": " + n, "  ", "    " );
         }
      }
      if( show_runs_needed ) {
         for( const auto& a : g.attributes ) {
            print( "runs a side for " + number( 100 * r.used.power, 2 ) + "% power, " + a.attribute + ( a.kind == test_kind::rate ? " rate down by " : " worse by " ) + needed_line( a ), "  ", "    " );
         }
      }
   }
   if( !r.unmatched.empty() ) {
      out << '\n';
   }
   for( const auto& u : r.unmatched ) {
      print( "not compared: " + u, "", "  " );
   }
   out << '\n';
   const std::string summary = wide ? summary_text( r ) + '\n' : wrapped( summary_text( r ), "", "  ", width );
   out << ( r.regression() ? red : bold ) << summary.substr( 0, summary.size() - 1 ) << reset << '\n';
   for( const auto& f : finding_lines( r ) ) {
      print( f, "  ", "    " );
   }
   if( !r.nothing_compared.empty() ) {
      print( "nothing tested: " + r.nothing_compared, "", "  " );
   }
}

void write_markdown( const result& r, std::ostream& out, bool show_runs_needed )
{
   const auto cell = []( std::string s ) {
      std::string o;
      for( char c : s ) {
         if( c == '|' ) {
            o += "\\|";
         }
         else {
            o += c;
         }
      }
      return o;
   };
   out << "### benchlog compare: " << cell( r.baseline_label ) << " → " << cell( r.candidate_label ) << "\n\n";
   out << "**" << summary_text( r ) << "**\n\n";
   if( !r.nothing_compared.empty() ) {
      out << "**Nothing tested: " << cell( r.nothing_compared ) << "**\n\n";
   }
   for( const auto& w : r.warnings ) {
      out << "> **Warning:** " << cell( w ) << "\n\n";
   }
   for( const auto& n : r.notes ) {
      out << "*" << cell( n ) << "*\n\n";
   }
   for( const auto& f : finding_lines( r ) ) {
      out << "- " << cell( f ) << '\n';
   }
   for( const auto& g : r.groups ) {
      out << "\n#### " << cell( group_title( g ) ) << " (" << g.baseline_runs << " vs " << g.candidate_runs << " runs)\n\n";
      for( const auto& n : g.notes ) {
         out << "> " << cell( n ) << "\n\n";
      }
      out << '|';
      for( const auto& h : headers ) {
         out << ' ' << h << " |";
      }
      out << "\n|";
      for( std::size_t c = 0; c < headers.size(); ++c ) {
         out << ( c == 0 || c == headers.size() - 1 ? "---|" : "---:|" );
      }
      out << '\n';
      const auto rows = table_cells( g, r.used.power );
      for( std::size_t i = 0; i < rows.size(); ++i ) {
         out << '|';
         for( std::size_t c = 0; c < rows[ i ].size(); ++c ) {
            const bool strong = c + 1 == rows[ i ].size() && ( g.attributes[ i ].outcome == verdict::regression || g.attributes[ i ].outcome == verdict::improvement );
            out << ' ' << ( strong ? "**" : "" ) << cell( rows[ i ][ c ] ) << ( strong ? "**" : "" ) << " |";
         }
         out << '\n';
      }
      for( const auto& a : g.attributes ) {
         for( const auto& n : a.notes ) {
            out << "\n*" << cell( a.attribute ) << ": " << cell( n ) << "*\n";
         }
         if( show_runs_needed ) {
            out << "\n*" << cell( a.attribute ) << ": runs a side for " << number( 100 * r.used.power, 2 ) << "% power to see a change of " << needed_line( a ) << "*\n";
         }
      }
   }
   if( !r.unmatched.empty() ) {
      out << "\nNot compared:\n";
      for( const auto& u : r.unmatched ) {
         out << "- " << cell( u ) << '\n';
      }
   }
   out << "\n<sub>rates: Wilson intervals, Newcombe difference, Fisher exact; time: Kaplan-Meier medians (Brookmeyer-Crowley), log-rank, Peto hazard ratio; others: medians, Hodges-Lehmann shift, Cliff's delta, Mann-Whitney U. "
       << number( 100 * ( 1 - r.used.alpha ), 3 ) << "% intervals. Methods: spec/compare.md.</sub>\n";
}

void write_json( const result& r, std::ostream& out )
{
   using json = nlohmann::ordered_json;
   const auto num = []( double v ) -> json { return std::isfinite( v ) ? json( v ) : json( nullptr ); };
   const auto range = [ & ]( const interval& i ) -> json { return json::array( { num( i.low ), num( i.high ) } ); };
   json groups = json::array();
   for( const auto& g : r.groups ) {
      json attributes = json::array();
      for( const auto& a : g.attributes ) {
         json needed = json::array();
         for( const auto& n : a.needed ) {
            needed.push_back( { { "change", n.change }, { "runs", n.runs == 0 ? json( nullptr ) : json( n.runs ) } } );
         }
         attributes.push_back( { { "attribute", a.attribute },
                                 { "kind", a.kind == test_kind::rate ? "rate" : a.kind == test_kind::time ? "time" : "numeric" },
                                 { "better", direction_name( a.better ) },
                                 { "test", a.test },
                                 { "n_baseline", a.n_baseline },
                                 { "n_candidate", a.n_candidate },
                                 { "baseline", num( a.baseline ) },
                                 { "baseline_ci", range( a.baseline_ci ) },
                                 { "candidate", num( a.candidate ) },
                                 { "candidate_ci", range( a.candidate_ci ) },
                                 { "change", std::isinf( a.change ) ? json( a.change > 0 ? "beyond limit" : "from beyond limit" ) : num( a.change ) },
                                 { "change_ci", range( a.change_ci ) },
                                 { "shift", num( a.shift ) },
                                 { "shift_ci", range( a.shift_ci ) },
                                 { "cliffs_delta", num( a.cliffs_delta ) },
                                 { "p", a.p },
                                 { "p_adjusted", a.p_adjusted },
                                 { "in_family", a.in_family },
                                 { "minimum_detectable_change", num( a.minimum_detectable ) },
                                 { "runs_needed", needed },
                                 { "verdict", verdict_name( a.outcome ) },
                                 { "notes", a.notes } } );
      }
      groups.push_back( { { "experiment", g.experiment },
                          { "baseline_planner", g.baseline_planner },
                          { "candidate_planner", g.candidate_planner },
                          { "baseline_runs", g.baseline_runs },
                          { "candidate_runs", g.candidate_runs },
                          { "time_limit", num( g.time_limit ) },
                          { "notes", g.notes },
                          { "attributes", attributes } } );
   }
   json thresholds = json::object();
   for( const auto& [ name, t ] : r.used.thresholds ) {
      thresholds[ name ] = { { "value", t.value }, { "unit", t.points ? "pt" : "relative" } };
   }
   const json doc = { { "schema", "https://github.com/benchlog/benchlog/spec/compare.schema.json" },
                      { "baseline", r.baseline_label },
                      { "candidate", r.candidate_label },
                      { "alpha", r.used.alpha },
                      { "correction", r.used.adjust == correction::holm ? "holm" : r.used.adjust == correction::bh ? "bh" : "none" },
                      { "power", r.used.power },
                      { "min_runs", r.used.min_runs },
                      { "thresholds", thresholds },
                      { "tests", r.tests },
                      { "regressions", r.regressions },
                      { "improvements", r.improvements },
                      { "verdict", r.regression() ? "regression" : r.nothing_compared.empty() ? "no regression" : "nothing tested" },
                      { "groups", groups },
                      { "unmatched", r.unmatched },
                      { "warnings", r.warnings },
                      { "notes", r.notes },
                      { "nothing_compared", r.nothing_compared.empty() ? json( nullptr ) : json( r.nothing_compared ) } };
   out << doc.dump( 2 ) << '\n';
}

}  // namespace benchlog::compare
