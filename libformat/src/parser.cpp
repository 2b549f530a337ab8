// The streaming parser: the grammar of grammar.hpp run over a text, with the
// actions of parser_*_actions.hpp that turn its lines into the events of
// parser.hpp, and the syntax errors it throws turned into diagnostics. Files,
// streams and CR line ends are handled in parser_input.cpp.
#include "benchlog/parser.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <tao/pegtl.hpp>

#include "parser_planner_actions.hpp"
#include "parser_preamble_actions.hpp"
#include "parser_row_actions.hpp"
#include "parser_run.hpp"
#include "parser_state.hpp"

namespace benchlog {

namespace detail {

namespace {

code code_from_message( std::string_view message, std::string_view& text )
{
   const std::size_t space = message.find( ' ' );
   const std::string_view id = message.substr( 0, space );
   text = space == std::string_view::npos ? message : message.substr( space + 1 );
   for( const auto& c : catalogue() ) {
      if( id == c.text ) {
         return c.id;
      }
   }
   text = message;
   return code::expected_planner_end;
}

}  // namespace

diagnostic make_diagnostic( code id, std::string message, const std::string& name, std::string_view input, const position& pos )
{
   diagnostic d;
   d.level = severity::error;
   d.id = id;
   d.message = std::move( message );
   d.file = name;
   d.pos = pos;
   if( pos.line > 0 ) {
      d.source_line = std::string( line_at( input, pos.byte ) );
   }
   return d;
}

namespace {

// A syntax error turned into a diagnostic, with the context the state knows.
diagnostic syntax_diagnostic( const pegtl::parse_error& e, const parse_state& s, const std::string& name )
{
   std::string_view text;
   const code id = code_from_message( e.message(), text );
   const auto& p = e.positions().front();
   position pos{ p.line, p.column, p.byte };
   std::string message( text );
   if( id == code::unterminated_block ) {
      pos = s.block_open;
      message = "multi-line block opened here is never closed by '|>>>'";
   }
   else if( id == code::expected_planner_end && p.byte >= s.input.size() ) {
      if( s.where == section::runs ) {
         message = fmt::format( "the log ends inside planner '{}' after {} run rows (declared: {})", s.planner.name.value, s.row_index, s.planner.run_count.count );
      }
      else if( s.where == section::progress_runs ) {
         message = fmt::format( "the log ends inside the progress data of planner '{}' after {} rows (declared: {})", s.planner.name.value, s.row_index, s.progress.run_count.count );
      }
   }
   else if( p.byte >= s.input.size() ) {
      message += ", found the end of the log";
   }
   return make_diagnostic( id, std::move( message ), name, s.input, pos );
}

}  // namespace

parse_result run_parser( std::string_view whole, const std::string& name, handler& h, const parse_options& options, bool cr_copy )
{
   pegtl::memory_input<> in( whole.data(), whole.size(), name );
   parse_result result;
   parse_state state( h, options, whole );
   h.on_begin( name, whole );
   try {
      pegtl::parse< g::logfile, action, g::control >( in, state );
      layout lines;
      const std::size_t lf = whole.find( '\n' );
      lines.crlf = lf != std::string_view::npos && lf > 0 && whole[ lf - 1 ] == '\r';
      lines.final_newline = !whole.empty() && whole.back() == '\n';
      lines.cr = cr_copy;
      h.on_end( lines );
      result.ok = true;
   }
   catch( const pegtl::parse_error& e ) {
      result.diagnostics.push_back( syntax_diagnostic( e, state, name ) );
   }
   result.detected = options.force_dialect.value_or( detect_dialect( state.pre ) );
   return result;
}

}  // namespace detail

bool tee_handler::wants_cells() const
{
   return std::any_of( m_targets.begin(), m_targets.end(), []( const handler* t ) { return t->wants_cells(); } );
}
void tee_handler::on_begin( std::string_view name, std::string_view input )
{
   for( auto* t : m_targets ) t->on_begin( name, input );
}
void tee_handler::on_preamble( const preamble& pre, dialect detected )
{
   for( auto* t : m_targets ) t->on_preamble( pre, detected );
}
void tee_handler::on_planner_begin( const planner_header& header )
{
   for( auto* t : m_targets ) t->on_planner_begin( header );
}
void tee_handler::on_run( const run_view& row )
{
   for( auto* t : m_targets ) t->on_run( row );
}
void tee_handler::on_progress_begin( const progress_header& header )
{
   for( auto* t : m_targets ) t->on_progress_begin( header );
}
void tee_handler::on_progress_run( const progress_run_view& row )
{
   for( auto* t : m_targets ) t->on_progress_run( row );
}
void tee_handler::on_planner_end( const position& dot )
{
   for( auto* t : m_targets ) t->on_planner_end( dot );
}
void tee_handler::on_end( const layout& lines )
{
   for( auto* t : m_targets ) t->on_end( lines );
}

}  // namespace benchlog
