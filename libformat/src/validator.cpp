// The validator: the semantic rules of spec/format.md section 4, checked over
// parser events. This file holds the public class, the diagnostics bookkeeping
// and the checks at the end of the log; the checks themselves are in
// validator_headers.cpp and validator_rows.cpp, the one-pass row check in cell_check.cpp.
#include "benchlog/validator.hpp"

#include <algorithm>
#include <istream>

#include <fmt/format.h>

#include "validator_impl.hpp"

namespace benchlog {

namespace {

// A message quotes log text: control bytes are escaped so that a terminal shows
// them, and a huge cell (a garbage line of megabytes) is cut in the middle.
std::string readable_message( std::string_view text )
{
   constexpr std::size_t longest = 400;
   constexpr std::size_t head = 240;
   constexpr std::size_t tail = 140;
   std::string out;
   const auto append = [ &out ]( std::string_view part ) {
      for( const char c : part ) {
         const auto u = static_cast< unsigned char >( c );
         if( u < 0x20 || u == 0x7f ) {
            out += fmt::format( "\\x{:02x}", u );
         }
         else {
            out += c;
         }
      }
   };
   if( text.size() > longest ) {
      append( text.substr( 0, head ) );
      out += " ... ";
      append( text.substr( text.size() - tail ) );
   }
   else {
      append( text );
   }
   return out;
}

}  // namespace

void validator::impl::add( code id, const position& pos, std::string message )
{
   const code_info& ci = info( id );
   if( notes_under ) {
      if( report.diagnostics.size() >= options.max_diagnostics ) {
         return;   // a note is not counted, nor missed
      }
      diagnostic d;
      d.level = severity::note;
      d.id = id;
      d.message = readable_message( message );
      d.file = report.file;
      d.pos = pos;
      d.source_line = std::string( line_at( input, pos.byte ) );
      report.diagnostics.push_back( std::move( d ) );
      order_bytes.push_back( *notes_under );
      return;
   }
   if( ci.level == severity::error ) {
      ++report.errors;
   }
   else if( ci.level == severity::warning ) {
      ++report.warnings;
   }
   if( report.diagnostics.size() >= options.max_diagnostics ) {
      ++report.dropped;
      return;
   }
   diagnostic d;
   d.level = ci.level;
   d.id = id;
   d.message = readable_message( message );
   d.file = report.file;
   d.pos = pos;
   if( pos.line > 0 ) {
      d.source_line = std::string( line_at( input, pos.byte ) );
   }
   report.diagnostics.push_back( std::move( d ) );
   order_bytes.push_back( pos.byte );
}

void validator::impl::add_once_per_column( std::size_t column, code id, const position& pos, std::string message )
{
   if( notes_under ) {
      add( id, pos, std::move( message ) );
      return;
   }
   const auto key = std::make_pair( column, id );
   const auto it = repeats.find( key );
   if( it != repeats.end() ) {
      ++it->second.more;
      return;
   }
   repeats.emplace( key, repeat{ report.diagnostics.size() } );
   add( id, pos, std::move( message ) );
}

void validator::impl::close_repeats()
{
   for( const auto& [ key, r ] : repeats ) {
      if( r.more > 0 && r.index < report.diagnostics.size() ) {
         report.diagnostics[ r.index ].message += fmt::format( " (and {} more in this column)", r.more );
      }
   }
   repeats.clear();
}

void validator::impl::on_end( const layout& lines )
{
   if( declared_planners && report.planners < *declared_planners ) {
      // Where the missing planner should start: the end of the log.
      const std::size_t last_lf = input.rfind( '\n' );
      const std::size_t lines_before = std::size_t( std::count( input.begin(), input.end(), '\n' ) );
      const position at = ( last_lf + 1 == input.size() ) ? position{ lines_before + 1, 1, input.size() } : position{ lines_before + 1, input.size() - ( last_lf == std::string_view::npos ? 0 : last_lf + 1 ) + 1, input.size() };
      add( code::planner_count_mismatch, at, fmt::format( "expected {} planners, found {}", *declared_planners, report.planners ) );
   }
   if( lines.crlf ) {
      add( code::crlf_line_ends, position{ 1, 1, 0 }, "lines end with CR LF" );
   }
   if( lines.cr ) {
      add( code::cr_line_ends, position{ 1, 1, 0 }, "lines end with a lone CR (classic Mac OS); read as LF, as the reference reads them" );
   }
   if( !lines.final_newline ) {
      const std::size_t start = input.rfind( '\n' ) == std::string_view::npos ? 0 : input.rfind( '\n' ) + 1;
      const std::size_t line = std::size_t( std::count( input.begin(), input.end(), '\n' ) ) + 1;
      add( code::no_final_newline, position{ line, input.size() - start + 1, input.size() }, "the last line has no newline" );
   }
}

const diagnostic* validation_report::first_error() const noexcept
{
   for( const auto& d : diagnostics ) {
      if( d.is_error() ) {
         return &d;
      }
   }
   return nullptr;
}

validator::validator( std::string file, validate_options options ) : m( std::make_unique< impl >() )
{
   m->options = std::move( options );
   m->report.file = std::move( file );
}

validator::~validator() = default;

void validator::on_begin( std::string_view /*name*/, std::string_view input )
{
   m->input = input;
}
void validator::on_progress_begin( const progress_header& header )
{
   m->on_progress_begin( header );
}
void validator::on_planner_end( const position& dot )
{
   m->on_planner_end( dot );
}
void validator::on_end( const layout& lines )
{
   m->on_end( lines );
}

validation_report validator::finish( const parse_result& parsed )
{
   auto& r = m->report;
   m->close_repeats();
   for( const auto& d : parsed.diagnostics ) {
      r.diagnostics.push_back( d );
      r.diagnostics.back().file = r.file;
      ++r.errors;
   }
   r.detected = parsed.detected;
   // File order; diagnostics without a position (I/O) first, notes after their error.
   std::vector< std::pair< std::pair< bool, std::size_t >, std::size_t > > keys;
   keys.reserve( r.diagnostics.size() );
   for( std::size_t k = 0; k < r.diagnostics.size(); ++k ) {
      const diagnostic& d = r.diagnostics[ k ];
      keys.push_back( { { d.pos.line != 0, k < m->order_bytes.size() ? m->order_bytes[ k ] : d.pos.byte }, k } );
   }
   std::stable_sort( keys.begin(), keys.end(), []( const auto& a, const auto& b ) { return a.first < b.first; } );
   std::vector< diagnostic > sorted;
   sorted.reserve( keys.size() );
   for( const auto& key : keys ) {
      sorted.push_back( std::move( r.diagnostics[ key.second ] ) );
   }
   r.diagnostics = std::move( sorted );
   if( m->options.strict ) {
      for( auto& d : r.diagnostics ) {
         if( d.level == severity::warning ) {
            d.level = severity::error;
         }
      }
      r.errors += r.warnings;
      r.warnings = 0;
   }
   return std::move( r );
}

namespace {

template< typename Parse >
validation_report validate_with( const std::string& name, const validate_options& options, Parse&& parse )
{
   validator check( name, options );
   parse_options po;
   po.force_dialect = options.force_dialect;
   po.max = options.max;
   return check.finish( parse( check, po ) );
}

}  // namespace

validation_report validate_file( const std::string& path, const validate_options& options )
{
   return validate_with( path == "-" ? std::string( "<stdin>" ) : path, options, [ & ]( handler& h, const parse_options& po ) { return parse_file( path, h, po ); } );
}

validation_report validate_stream( std::istream& in, const std::string& name, const validate_options& options )
{
   return validate_with( name, options, [ & ]( handler& h, const parse_options& po ) { return parse_stream( in, name, h, po ); } );
}

validation_report validate_string( std::string_view text, const std::string& name, const validate_options& options )
{
   return validate_with( name, options, [ & ]( handler& h, const parse_options& po ) { return parse_string( text, name, h, po ); } );
}

}  // namespace benchlog
