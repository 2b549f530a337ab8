// Paths the test suites share (set by tests/CMakeLists.txt).
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace benchlog::test {

inline std::filesystem::path source_dir() { return BENCHLOG_SOURCE_DIR; }
inline std::filesystem::path binary_dir() { return BENCHLOG_BINARY_DIR; }
inline std::filesystem::path shared_dir() { return BENCHLOG_SHARED_DIR; }
inline std::filesystem::path fixtures_dir() { return source_dir() / "fixtures"; }
inline std::filesystem::path benchlog_exe() { return BENCHLOG_EXE; }

// The files of a folder with the given extension, sorted; empty if the folder is absent.
inline std::vector< std::filesystem::path > files_in( const std::filesystem::path& dir, const std::string& extension )
{
   std::vector< std::filesystem::path > out;
   std::error_code ec;
   for( const auto& e : std::filesystem::directory_iterator( dir, ec ) ) {
      if( e.is_regular_file() && e.path().extension() == extension ) {
         out.push_back( e.path() );
      }
   }
   std::sort( out.begin(), out.end() );
   return out;
}

inline bool have_shared_corpus() { return std::filesystem::exists( shared_dir() / "corpus" / "public" ); }

}  // namespace benchlog::test
