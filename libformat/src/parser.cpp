// The streaming parser: the grammar of grammar.hpp with actions that turn lines
// into the events of parser.hpp.
// Long because the actions of every rule and the state they share (the block
// being read, positions, the row buffers) form one state machine; the row splitting and
// file mapping it uses live in text.hpp and input_files.cpp.
#include "benchlog/parser.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <istream>
#include <memory>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>
#include <tao/pegtl.hpp>

#include "grammar.hpp"
#include "input_files.hpp"
#include "text.hpp"

namespace benchlog {

namespace {

namespace pegtl = tao::pegtl;
namespace g = grammar;

enum class section { preamble, planner_header, runs, progress_header, progress_runs, after_planner };

struct parse_state {
   handler& out;
   const parse_options& options;
   std::string_view input;

   preamble pre;
   planner_header planner;
   progress_header progress;
   std::optional< multi_line_block > block;   // the last multi-line block read
   position block_open;

   section where = section::preamble;
   std::size_t planners = 0;
   std::size_t row_index = 0;
   std::vector< std::string_view > cells;
   std::vector< std::vector< std::string_view > > samples;
   std::size_t sample_count = 0;

   bool split_rows = true;   // false when no handler reads the cells (handler::wants_cells)

   parse_state( handler& h, const parse_options& o, std::string_view in ) : out( h ), options( o ), input( in ), split_rows( h.wants_cells() ) {}
};

// From the input's iterator: in.position() would copy the source name (a heap
// allocation per row for a long path).
template< typename ActionInput >
position position_of( const ActionInput& in )
{
   const auto& i = in.iterator();
   return position{ i.line, i.column, i.byte };
}

// The line matched by a line rule, without its line end.
template< typename ActionInput >
std::string_view line_of( const ActionInput& in )
{
   return detail::chomp( in.string_view() );
}

// The text after a keyword ("Running on" + " " + host); the single separating space is dropped.
template< typename ActionInput >
text_line after_keyword( const ActionInput& in, std::size_t keyword_length )
{
   std::string_view rest = line_of( in ).substr( keyword_length );
   if( !rest.empty() && rest.front() == ' ' ) {
      rest.remove_prefix( 1 );
   }
   return text_line{ std::string( rest ), position_of( in ) };
}

// "<count> <words>" as in "23 properties for each run".
template< typename ActionInput >
count_line count_of( const ActionInput& in )
{
   const std::string_view line = line_of( in );
   const std::size_t space = line.find( ' ' );
   return count_line{ std::string( line.substr( 0, space ) ), std::string( space == std::string_view::npos ? std::string_view() : line.substr( space + 1 ) ), position_of( in ) };
}

// "<value> <words>" as in "0.1 seconds per run".
template< typename ActionInput >
text_line leading_token( const ActionInput& in )
{
   const std::string_view line = line_of( in );
   return text_line{ std::string( line.substr( 0, line.find( ' ' ) ) ), position_of( in ) };
}

// Limits against hostile input: a parse error (E117) at the offending line.
template< typename ActionInput >
void enforce( bool within, const ActionInput& in, const char* what, std::uint64_t limit )
{
   if( !within ) {
      throw pegtl::parse_error( fmt::format( "E117 {} exceeds the limit of {}", what, limit ), in.position() );
   }
}

template< typename ActionInput >
void enforce_line_length( std::string_view line, const ActionInput& in, const parse_state& s )
{
   enforce( line.size() <= s.options.max.max_line_length, in, "line length", s.options.max.max_line_length );
}

template< typename Rule >
struct action : pegtl::nothing< Rule >
{};

template<>
struct action< g::version >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      const std::string_view line = line_of( in );
      const std::size_t at = line.find( " version" );
      s.pre.library = text_line{ std::string( line.substr( 0, at ) ), position_of( in ) };
      std::string_view rest = line.substr( at + 8 );
      if( !rest.empty() ) {
         s.pre.version = text_line{ std::string( rest.substr( 1 ) ), position_of( in ) };
      }
   }
};

template<>
struct action< g::metadata_line >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.metadata.push_back( metadata_line{ std::string( line_of( in ) ), position_of( in ) } );
   }
};

template<>
struct action< g::experiment >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.experiment = after_keyword( in, 10 );
   }
};

template<>
struct action< g::exp_property_count >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.experiment_property_count = count_of( in );
   }
};

template<>
struct action< g::exp_property >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      const std::string_view line = line_of( in );
      const std::size_t eq = line.find( " = " );
      const std::string_view key = line.substr( 0, eq );
      experiment_property p;
      // The reference reader takes the last word of the key as the type.
      const std::size_t space = key.rfind( ' ' );
      if( space == std::string_view::npos || space + 1 == key.size() ) {
         p.name = std::string( key );
      }
      else {
         p.name = std::string( key.substr( 0, space ) );
         p.type = std::string( key.substr( space + 1 ) );
      }
      p.value = std::string( line.substr( eq + 3 ) );
      p.pos = position_of( in );
      enforce( s.pre.experiment_properties.size() < s.options.max.max_experiment_properties, in, "number of experiment properties", s.options.max.max_experiment_properties );
      s.pre.experiment_properties.push_back( std::move( p ) );
   }
};

template<>
struct action< g::hostname >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.hostname = after_keyword( in, 10 );
   }
};

template<>
struct action< g::date >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.date = after_keyword( in, 11 );
   }
};

template<>
struct action< g::goal_name >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.goal_name = after_keyword( in, 9 );
   }
};

template<>
struct action< g::start_name >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.start_name = after_keyword( in, 10 );
   }
};

template<>
struct action< g::block_open >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.block_open = position_of( in );
   }
};

template<>
struct action< g::block_text >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.block = multi_line_block{ in.string(), s.block_open };
   }
};

template<>
struct action< g::setup >
{
   template< typename ActionInput >
   static void apply( const ActionInput& /*in*/, parse_state& s )
   {
      s.pre.setup = std::move( s.block );
      s.block.reset();
   }
};

template<>
struct action< g::cpuinfo >
{
   template< typename ActionInput >
   static void apply( const ActionInput& /*in*/, parse_state& s )
   {
      s.pre.cpuinfo = std::move( s.block );
      s.block.reset();
   }
};

template<>
struct action< g::random_seed >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.seed = leading_token( in );
   }
};

template<>
struct action< g::time_limit >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.time_limit = leading_token( in );
   }
};

template<>
struct action< g::memory_limit >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.memory_limit = leading_token( in );
   }
};

template<>
struct action< g::num_runs >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.run_count = leading_token( in );
   }
};

template<>
struct action< g::total_time >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.total_time = leading_token( in );
   }
};

template<>
struct action< g::num_enums >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.enum_count = count_of( in );
   }
};

template<>
struct action< g::enum_ >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      const std::string_view line = line_of( in );
      enum_decl e;
      std::size_t bar = line.find( '|' );
      e.name = std::string( line.substr( 0, bar ) );
      while( bar != std::string_view::npos ) {
         const std::size_t next = line.find( '|', bar + 1 );
         e.values.emplace_back( line.substr( bar + 1, next == std::string_view::npos ? std::string_view::npos : next - bar - 1 ) );
         bar = next;
      }
      e.pos = position_of( in );
      enforce( e.values.size() <= s.options.max.max_enum_values, in, "number of enum values", s.options.max.max_enum_values );
      s.pre.enums.push_back( std::move( e ) );
   }
};

template<>
struct action< g::num_planners >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.planner_count = count_of( in );
      s.out.on_preamble( s.pre, s.options.force_dialect.value_or( detect_dialect( s.pre ) ) );
      s.where = section::after_planner;
   }
};

template<>
struct action< g::planner_name >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      enforce( ++s.planners < s.options.max.max_planners + 1, in, "number of planners", s.options.max.max_planners );
      enforce_line_length( line_of( in ), in, s );
      s.planner = planner_header{};
      s.planner.name = text_line{ std::string( line_of( in ) ), position_of( in ) };
      s.where = section::planner_header;
   }
};

template<>
struct action< g::num_common_properties >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.planner.common_count = count_of( in );
   }
};

template<>
struct action< g::planner_property >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      const std::string_view line = line_of( in );
      const std::size_t eq = line.find( " = " );
      enforce( s.planner.common.size() < s.options.max.max_properties, in, "number of common properties", s.options.max.max_properties );
      s.planner.common.push_back( common_property{ std::string( line.substr( 0, eq ) ), std::string( line.substr( eq + 3 ) ), position_of( in ) } );
   }
};

template<>
struct action< g::num_run_properties >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.planner.property_count = count_of( in );
   }
};

// "name words TYPE": the last word is the type when there is more than one.
template< typename ActionInput >
property_decl property_of( const ActionInput& in )
{
   const std::string_view line = line_of( in );
   const std::size_t space = line.rfind( ' ' );
   // No type word after a final space: the whole line is an (untyped) name.
   if( space == std::string_view::npos || space + 1 == line.size() ) {
      return property_decl{ std::string( line ), std::string(), position_of( in ) };
   }
   return property_decl{ std::string( line.substr( 0, space ) ), std::string( line.substr( space + 1 ) ), position_of( in ) };
}

template<>
struct action< g::property >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      enforce( s.planner.properties.size() < s.options.max.max_properties, in, "number of run properties", s.options.max.max_properties );
      s.planner.properties.push_back( property_of( in ) );
   }
};

template<>
struct action< g::num_run_measurements >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.planner.run_count = count_of( in );
      s.out.on_planner_begin( s.planner );
      s.where = section::runs;
      s.row_index = 0;
   }
};

template<>
struct action< g::run_measurement >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      run_view row;
      row.line = line_of( in );
      enforce_line_length( row.line, in, s );
      enforce( s.row_index < s.options.max.max_runs, in, "number of runs of one planner", s.options.max.max_runs );
      if( s.split_rows ) {
         row.trailing_separator = detail::split_run_row( row.line, s.cells, s.options.max.max_properties + 1 );
         row.cells = &s.cells;
      }
      row.index = s.row_index++;
      row.pos = position_of( in );
      s.out.on_run( row );
   }
};

template<>
struct action< g::num_progress_properties >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.progress = progress_header{};
      s.progress.property_count = count_of( in );
      s.where = section::progress_header;
   }
};

template<>
struct action< g::progress_property >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      enforce( s.progress.properties.size() < s.options.max.max_properties, in, "number of progress properties", s.options.max.max_properties );
      s.progress.properties.push_back( property_of( in ) );
   }
};

template<>
struct action< g::num_progress_runs >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.progress.run_count = count_of( in );
      s.out.on_progress_begin( s.progress );
      s.where = section::progress_runs;
      s.row_index = 0;
   }
};

template<>
struct action< g::progress_measurement >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      progress_run_view row;
      row.line = line_of( in );
      enforce_line_length( row.line, in, s );
      enforce( s.row_index < s.options.max.max_runs, in, "number of progress rows of one planner", s.options.max.max_runs );
      if( s.split_rows ) {
         s.sample_count = detail::split_progress_row( row.line, s.samples, s.options.max.max_progress_samples );
      }
      else if( row.line.size() >= s.options.max.max_progress_samples ) {
         // A shorter row cannot hold as many samples as the limit: no need to count.
         s.sample_count = detail::count_progress_samples( row.line, s.options.max.max_progress_samples );
      }
      else {
         s.sample_count = 0;
      }
      enforce( s.sample_count < s.options.max.max_progress_samples, in, "number of samples in one progress row", s.options.max.max_progress_samples );
      if( s.split_rows ) {
         // samples keeps its capacity across rows; only the first sample_count are this row's.
         s.samples.resize( s.sample_count );
         row.samples = &s.samples;
      }
      row.index = s.row_index++;
      row.pos = position_of( in );
      s.out.on_progress_run( row );
   }
};

template<>
struct action< g::planner_end >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.out.on_planner_end( position_of( in ) );
      s.where = section::after_planner;
   }
};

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

template< typename Input >
parse_result run_parser( Input& in, std::string_view whole, const std::string& name, handler& h, const parse_options& options, bool cr_copy = false )
{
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

parse_result io_failure( const std::string& name, const std::string& why )
{
   parse_result r;
   r.diagnostics.push_back( make_diagnostic( code::io_error, why, name, {}, {} ) );
   return r;
}

// Lines that end with a lone CR (classic Mac OS), told by the first line end.
// Python's universal newlines read them as LF, and so does the reference reader.
bool cr_line_ends( std::string_view whole ) noexcept
{
   const std::size_t end = whole.find_first_of( "\r\n" );
   return end != std::string_view::npos && whole[ end ] == '\r' && ( end + 1 == whole.size() || whole[ end + 1 ] != '\n' );
}

// Such a log is parsed from a copy whose lone CRs are LFs: byte for byte the same
// length, so every position in a diagnostic is that of the original. CR LF pairs
// stay as they are (the grammar reads them as line ends too).
parse_result parse_cr_copy( std::string_view whole, const std::string& name, handler& h, const parse_options& options )
{
   detail::temp_file copy( "benchlog-cr" );
   if( copy.fd < 0 ) {
      return io_failure( name, fmt::format( "cannot create a temporary file for a log with CR line ends: {}", std::strerror( errno ) ) );
   }
   std::string chunk;
   constexpr std::size_t chunk_size = std::size_t( 1 ) << 16;
   for( std::size_t at = 0; at < whole.size(); at += chunk_size ) {
      chunk.assign( whole.substr( at, chunk_size ) );
      for( std::size_t i = 0; i < chunk.size(); ++i ) {
         if( chunk[ i ] == '\r' && ( at + i + 1 == whole.size() || whole[ at + i + 1 ] != '\n' ) ) {
            chunk[ i ] = '\n';
         }
      }
      if( !copy.write( chunk.data(), chunk.size() ) ) {
         return io_failure( name, fmt::format( "cannot write a temporary file for a log with CR line ends: {}", std::strerror( errno ) ) );
      }
   }
   try {
      const detail::mapped_file mapped( copy.path );
      pegtl::memory_input<> in( mapped.text().data(), mapped.text().size(), name );
      return run_parser( in, mapped.text(), name, h, options, true );
   }
   catch( const std::system_error& e ) {
      return io_failure( name, fmt::format( "cannot read: {}", e.code().message() ) );
   }
}

parse_result empty_input( const std::string& name )
{
   parse_result r;
   r.diagnostics.push_back( make_diagnostic( code::empty_input, "empty log: expected 'Experiment <name>' or a version line", name, {}, position{ 1, 1, 0 } ) );
   return r;
}

}  // namespace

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

parse_result parse_string( std::string_view text, const std::string& name, handler& h, const parse_options& options )
{
   if( text.empty() ) {
      return empty_input( name );
   }
   if( text.size() > options.max.max_input_size ) {
      return io_failure( name, fmt::format( "input of {} bytes exceeds the limit of {} bytes", text.size(), options.max.max_input_size ) );
   }
   if( cr_line_ends( text ) ) {
      return parse_cr_copy( text, name, h, options );
   }
   pegtl::memory_input<> in( text.data(), text.size(), name );
   return run_parser( in, text, name, h, options );
}

parse_result parse_file( const std::string& path, handler& h, const parse_options& options )
{
   if( path == "-" ) {
      return parse_stream( std::cin, "<stdin>", h, options );
   }
   struct stat st{};
   if( ::stat( path.c_str(), &st ) != 0 ) {
      return io_failure( path, fmt::format( "cannot open: {}", std::strerror( errno ) ) );
   }
   if( S_ISDIR( st.st_mode ) ) {
      return io_failure( path, "cannot read: is a directory" );
   }
   if( !S_ISREG( st.st_mode ) ) {
      // A pipe or device cannot be mapped: read it as a stream.
      std::ifstream stream( path, std::ios::binary );
      if( !stream ) {
         return io_failure( path, fmt::format( "cannot open: {}", std::strerror( errno ) ) );
      }
      return parse_stream( stream, path, h, options );
   }
   if( st.st_size == 0 ) {
      return empty_input( path );
   }
   if( std::uint64_t( st.st_size ) > options.max.max_input_size ) {
      return io_failure( path, fmt::format( "file of {} bytes exceeds the limit of {} bytes", st.st_size, options.max.max_input_size ) );
   }
   try {
      const detail::mapped_file mapped( path );
      const std::string_view whole = mapped.text();
      if( cr_line_ends( whole ) ) {
         return parse_cr_copy( whole, path, h, options );
      }
      pegtl::memory_input<> in( whole.data(), whole.size(), path );
      return run_parser( in, whole, path, h, options );
   }
   catch( const std::system_error& e ) {
      return io_failure( path, fmt::format( "cannot read: {}", e.code().message() ) );
   }
}

parse_result parse_stream( std::istream& stream, const std::string& name, handler& h, const parse_options& options )
{
   // Spool to an unlinked temporary file so that the parser can map it: the
   // heap stays small however long the stream is.
   detail::temp_file spooled( "benchlog-stdin" );
   if( spooled.fd < 0 ) {
      return io_failure( name, fmt::format( "cannot create a temporary file: {}", std::strerror( errno ) ) );
   }
   std::vector< char > buffer( 1 << 16 );
   std::uint64_t total = 0;
   while( stream ) {
      stream.read( buffer.data(), std::streamsize( buffer.size() ) );
      const auto n = std::size_t( stream.gcount() );
      total += n;
      if( total > options.max.max_input_size ) {
         return io_failure( name, fmt::format( "input exceeds the limit of {} bytes", options.max.max_input_size ) );
      }
      if( !spooled.write( buffer.data(), n ) ) {
         return io_failure( name, fmt::format( "cannot spool standard input: {}", std::strerror( errno ) ) );
      }
   }
   if( total == 0 ) {
      return empty_input( name );
   }
   try {
      const detail::mapped_file mapped( spooled.path );
      const std::string_view whole = mapped.text();
      if( cr_line_ends( whole ) ) {
         return parse_cr_copy( whole, name, h, options );
      }
      pegtl::memory_input<> in( whole.data(), whole.size(), name );
      return run_parser( in, whole, name, h, options );
   }
   catch( const std::system_error& e ) {
      return io_failure( name, fmt::format( "cannot read: {}", e.code().message() ) );
   }
}

}  // namespace benchlog
