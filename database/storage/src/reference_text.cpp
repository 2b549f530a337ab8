// The reference's way of reading text (reference_text.hpp).
#include "reference_text.hpp"

namespace benchlog::storage::detail {

namespace {

// What Python's str.split() and str.strip() take for whitespace (ASCII part).
bool py_space( char c ) noexcept
{
   return c == ' ' || ( c >= '\t' && c <= '\r' ) || ( c >= '\x1c' && c <= '\x1f' );
}

}  // namespace

std::vector< std::string_view > py_split( std::string_view s )
{
   std::vector< std::string_view > out;
   std::size_t i = 0;
   while( i < s.size() ) {
      while( i < s.size() && py_space( s[ i ] ) ) {
         ++i;
      }
      const std::size_t start = i;
      while( i < s.size() && !py_space( s[ i ] ) ) {
         ++i;
      }
      if( i > start ) {
         out.push_back( s.substr( start, i - start ) );
      }
   }
   return out;
}

std::string_view py_strip( std::string_view s ) noexcept
{
   while( !s.empty() && py_space( s.front() ) ) {
      s.remove_prefix( 1 );
   }
   while( !s.empty() && py_space( s.back() ) ) {
      s.remove_suffix( 1 );
   }
   return s;
}

std::string universal_newlines( std::string_view s )
{
   std::string out;
   out.reserve( s.size() );
   for( std::size_t i = 0; i < s.size(); ++i ) {
      if( s[ i ] == '\r' ) {
         out += '\n';
         if( i + 1 < s.size() && s[ i + 1 ] == '\n' ) {
            ++i;
         }
      }
      else {
         out += s[ i ];
      }
   }
   return out;
}

std::string join( const std::vector< std::string_view >& parts, std::size_t count, std::string_view separator )
{
   std::string out;
   for( std::size_t i = 0; i < count; ++i ) {
      if( i > 0 ) {
         out += separator;
      }
      out += parts[ i ];
   }
   return out;
}

std::string whole_name( const text_line& t, std::string_view raw_line )
{
   const std::string_view s = py_strip( t.value );
   if( !s.empty() ) {
      return std::string( s );
   }
   const auto tokens = py_split( raw_line );
   return tokens.empty() ? std::string() : std::string( tokens.back() );
}

bool reference_block( std::string_view input, std::size_t& at, std::string& text )
{
   text.clear();
   while( at < input.size() ) {
      std::size_t end = input.find( '\n', at );
      end = end == std::string_view::npos ? input.size() : end + 1;
      const std::string_view line = input.substr( at, end - at );
      at = end;
      if( line.substr( 0, 4 ) == "|>>>" ) {
         return true;
      }
      text += line;
   }
   return false;
}

std::size_t next_line( std::string_view input, std::size_t at ) noexcept
{
   const std::size_t end = input.find( '\n', at );
   return end == std::string_view::npos ? input.size() : end + 1;
}

}  // namespace benchlog::storage::detail
