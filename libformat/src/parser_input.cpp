// The parser's input: a string, a file (mapped), a stream (spooled to a
// temporary file and mapped) or standard input, with the limits on size checked
// first, and logs with lone CR line ends parsed from a copy.
#include "benchlog/parser.hpp"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <optional>
#include <fstream>
#include <iostream>
#include <istream>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <vector>
#include <sys/stat.h>

#include <fmt/format.h>

#include "benchlog/inputs.hpp"
#include "input_files.hpp"
#include "parser_run.hpp"

namespace benchlog {

namespace {

parse_result io_failure( const std::string& name, const std::string& why )
{
   parse_result r;
   r.diagnostics.push_back( detail::make_diagnostic( code::io_error, why, name, {}, {} ) );
   return r;
}

// An SQLite database, a compressed log or other binary data given as a log: one
// error that says what it is (E003), instead of the syntax error its first bytes
// would give and a source line of NUL bytes.
std::optional< parse_result > binary_failure( std::string_view whole, const std::string& name )
{
   const auto b = detect_binary( whole.substr( 0, 4096 ) );
   if( !b ) {
      return std::nullopt;
   }
   parse_result r;
   r.diagnostics.push_back( detail::make_diagnostic( code::binary_input, describe( *b ), name, {}, {} ) );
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
      const detail::mapped_file mapped( copy.fd, copy.path );
      return detail::run_parser( mapped.text(), name, h, options, true );
   }
   catch( const std::system_error& e ) {
      return io_failure( name, fmt::format( "cannot read: {}", e.code().message() ) );
   }
}

// A regular file (a path, or the descriptor of a temp_file), mapped and parsed under the given name.
template< typename File >
parse_result parse_mapped( const File& file, const std::string& name, handler& h, const parse_options& options )
{
   try {
      const detail::mapped_file mapped = [ & ] {
         if constexpr( std::is_same_v< File, detail::temp_file > ) {
            return detail::mapped_file( file.fd, file.path );
         }
         else {
            return detail::mapped_file( file );
         }
      }();
      const std::string_view whole = mapped.text();
      if( auto binary = binary_failure( whole, name ) ) {
         return std::move( *binary );
      }
      if( cr_line_ends( whole ) ) {
         return parse_cr_copy( whole, name, h, options );
      }
      return detail::run_parser( whole, name, h, options );
   }
   catch( const std::system_error& e ) {
      return io_failure( name, fmt::format( "cannot read: {}", e.code().message() ) );
   }
}

parse_result empty_input( const std::string& name )
{
   parse_result r;
   r.diagnostics.push_back( detail::make_diagnostic( code::empty_input, "empty log: expected 'Experiment <name>' or a version line", name, {}, position{ 1, 1, 0 } ) );
   return r;
}

}  // namespace

parse_result parse_string( std::string_view text, const std::string& name, handler& h, const parse_options& options )
{
   if( text.empty() ) {
      return empty_input( name );
   }
   if( text.size() > options.max.max_input_size ) {
      return io_failure( name, fmt::format( "input of {} bytes exceeds the limit of {} bytes", text.size(), options.max.max_input_size ) );
   }
   if( auto binary = binary_failure( text, name ) ) {
      return std::move( *binary );
   }
   if( cr_line_ends( text ) ) {
      return parse_cr_copy( text, name, h, options );
   }
   return detail::run_parser( text, name, h, options );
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
   return parse_mapped( path, path, h, options );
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
   return parse_mapped( spooled, name, h, options );
}

}  // namespace benchlog
