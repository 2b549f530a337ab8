#include "benchlog/inputs.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace benchlog {

namespace {

struct signature {
   std::string_view magic;
   const char* what;
   const char* hint;
};

using namespace std::string_view_literals;

const std::array< signature, 9 > signatures = { {
   { "SQLite format 3\0"sv, "an SQLite database", "try `benchlog info` (or `benchlog export` to get the logs back)" },
   { "\x1f\x8b"sv, "a gzip-compressed file", "decompress it first (gunzip)" },
   { "BZh"sv, "a bzip2-compressed file", "decompress it first (bunzip2)" },
   { "\xfd" "7zXZ\0"sv, "an xz-compressed file", "decompress it first (unxz)" },
   { "\x28\xb5\x2f\xfd"sv, "a zstd-compressed file", "decompress it first (unzstd)" },
   { "PK\x03\x04"sv, "a zip archive", "extract the logs first (unzip)" },
   { "%PDF-"sv, "a PDF document", "" },
   { "\x89PNG\r\n\x1a\n"sv, "a PNG image", "" },
   { "\x7f" "ELF"sv, "an executable (ELF)", "" },
} };

bool text_byte( unsigned char c ) noexcept
{
   return c >= 0x20 || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r' || c == 0x1b;
}

}  // namespace

std::optional< binary_input > detect_binary( std::string_view head ) noexcept
{
   try {
      for( const auto& s : signatures ) {
         if( head.substr( 0, s.magic.size() ) == s.magic ) {
            return binary_input{ s.what, s.hint };
         }
      }
      head = head.substr( 0, 4096 );
      const auto odd = std::size_t( std::count_if( head.begin(), head.end(), []( char c ) { return !text_byte( static_cast< unsigned char >( c ) ); } ) );
      if( !head.empty() && odd * 16 > head.size() ) {
         return binary_input{ "binary data (" + std::to_string( odd ) + " of its first " + std::to_string( head.size() ) + " bytes are control bytes)", "" };
      }
   }
   catch( ... ) {   // std::bad_alloc of a message: say nothing rather than fail the read
   }
   return std::nullopt;
}

std::optional< binary_input > detect_binary_file( const std::string& path )
{
   const int fd = ::open( path.c_str(), O_RDONLY | O_CLOEXEC );
   if( fd < 0 ) {
      return std::nullopt;
   }
   char head[ 4096 ];
   ssize_t n = 0;
   do {
      n = ::read( fd, head, sizeof( head ) );
   } while( n < 0 && errno == EINTR );
   ::close( fd );
   return n > 0 ? detect_binary( std::string_view( head, std::size_t( n ) ) ) : std::nullopt;
}

std::string describe( const binary_input& b )
{
   return "not a text log but " + b.what + ( b.hint.empty() ? std::string() : ": " + b.hint );
}

expanded_inputs input_files( const std::vector< std::string >& arguments )
{
   expanded_inputs out;
   for( const auto& a : arguments ) {
      struct stat st {};
      if( a == "-" || ::stat( a.c_str(), &st ) != 0 || !S_ISDIR( st.st_mode ) ) {
         out.files.push_back( a );
         continue;
      }
      DIR* dir = ::opendir( a.c_str() );
      if( dir == nullptr ) {
         out.errors.push_back( a + ": cannot list the directory: " + std::strerror( errno ) );
         continue;
      }
      const std::string prefix = a.back() == '/' ? a : a + "/";
      std::vector< std::string > logs;
      while( const dirent* e = ::readdir( dir ) ) {
         const std::string_view name = e->d_name;
         if( name.size() <= 4 || name.substr( name.size() - 4 ) != ".log" || name.front() == '.' ) {
            continue;
         }
         std::string path = prefix + std::string( name );
         struct stat fst {};
         if( ::stat( path.c_str(), &fst ) == 0 && S_ISREG( fst.st_mode ) ) {
            logs.push_back( std::move( path ) );
         }
      }
      ::closedir( dir );
      std::sort( logs.begin(), logs.end() );
      if( logs.empty() ) {
         out.errors.push_back( a + ": is a directory without a *.log file" );
         continue;
      }
      out.notes.push_back( a + ": " + std::to_string( logs.size() ) + ( logs.size() == 1 ? " log" : " logs" ) + " (its *.log files, sorted by name)" );
      out.files.insert( out.files.end(), logs.begin(), logs.end() );
   }
   return out;
}

}  // namespace benchlog
