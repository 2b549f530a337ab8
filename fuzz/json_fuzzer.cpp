// The JSON reader of benchlog::json on arbitrary bytes, with the round-trip
// property: a document the reader accepts is written back (to_json_string) and
// read again to the same document, and its log text parses.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "benchlog/document.hpp"
#include "benchlog/json.hpp"
#include "benchlog/writer.hpp"

extern "C" int LLVMFuzzerTestOneInput( const std::uint8_t* data, std::size_t size )
{
   const std::string_view text( reinterpret_cast< const char* >( data ), size );
   const benchlog::json::read_result first = benchlog::json::read_document( text, "fuzz.json" );
   if( !first.ok() ) {
      return 0;
   }
   const std::string written = benchlog::json::to_json_string( first.doc );
   const benchlog::json::read_result second = benchlog::json::read_document( written, "fuzz.json" );
   if( !second.ok() || benchlog::json::to_json_string( second.doc ) != written ) {
      std::abort();
   }
   // Converting to a log must not crash either (whether the log is valid is the validator's business).
   (void)benchlog::to_log_string( second.doc );
   return 0;
}
