// Helpers of the format test suite: files, expected diagnostics.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "benchlog/validator.hpp"
#include "process.hpp"
#include "temp_dir.hpp"
#include "test_paths.hpp"

namespace benchlog::test {

namespace fs = std::filesystem;

inline std::string slurp( const fs::path& p )
{
   std::ifstream in( p, std::ios::binary );
   std::ostringstream s;
   s << in.rdbuf();
   return s.str();
}

inline void spit( const fs::path& p, const std::string& text )
{
   std::ofstream out( p, std::ios::binary | std::ios::trunc );
   out << text;
}

// The fixture's expected diagnostics: "LINE:COLUMN CODE" lines and an optional
// "dialect NAME" (fixtures/README.md).
struct expectation {
   std::optional< std::string > dialect;
   std::vector< std::string > diagnostics;
};

inline std::optional< expectation > read_expected( const fs::path& log )
{
   fs::path file = log;
   file.replace_extension( ".expected" );
   if( !fs::exists( file ) ) {
      return std::nullopt;
   }
   expectation e;
   std::istringstream in( slurp( file ) );
   for( std::string line; std::getline( in, line ); ) {
      if( line.empty() || line[ 0 ] == '#' ) {
         continue;
      }
      if( line.rfind( "dialect ", 0 ) == 0 ) {
         e.dialect = line.substr( 8 );
      }
      else {
         e.diagnostics.push_back( line );
      }
   }
   return e;
}

// The report in the form of an .expected file.
inline std::vector< std::string > positions_and_codes( const validation_report& r )
{
   std::vector< std::string > out;
   for( const auto& d : r.diagnostics ) {
      out.push_back( std::to_string( d.pos.line ) + ":" + std::to_string( d.pos.column ) + " " + std::string( code_text( d.id ) ) );
   }
   return out;
}

inline std::string joined( const std::vector< std::string >& lines )
{
   std::string out;
   for( const auto& l : lines ) {
      out += l + "\n";
   }
   return out;
}

// The fixtures of this suite: valid/, invalid/ and invalid/strict/.
inline std::vector< fs::path > valid_fixtures() { return files_in( fixtures_dir() / "valid", ".log" ); }
inline std::vector< fs::path > invalid_fixtures() { return files_in( fixtures_dir() / "invalid", ".log" ); }
inline std::vector< fs::path > strict_fixtures() { return files_in( fixtures_dir() / "invalid" / "strict", ".log" ); }

inline std::vector< fs::path > corpus_logs()
{
   std::vector< fs::path > out;
   for( const char* dir : { "public", "dialects" } ) {
      for( auto& p : files_in( shared_dir() / "corpus" / dir, ".log" ) ) {
         out.push_back( std::move( p ) );
      }
   }
   return out;
}

// A label for SCOPED_TRACE: folder and name.
inline std::string label( const fs::path& p )
{
   return p.parent_path().filename().string() + "/" + p.filename().string();
}

}  // namespace benchlog::test
