// Parser and validator on arbitrary bytes, with the round-trip property:
// whatever the parser accepts, the writer writes and the parser reads back to the
// same model (compared through the writer, which is canonical). One exception: the
// binary-data check (E003) is a heuristic on the first 4 KiB (more than 1 byte in 16 a
// control byte), and the writer's text can be shorter than the input, so a log just under
// the ratio can come back just over it (found by this fuzzer, 2026-12-22): such a text is
// not read back.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "benchlog/document.hpp"
#include "benchlog/inputs.hpp"
#include "benchlog/writer.hpp"

extern "C" int LLVMFuzzerTestOneInput( const std::uint8_t* data, std::size_t size )
{
   const std::string_view text( reinterpret_cast< const char* >( data ), size );
   const benchlog::read_result first = benchlog::read_string( text, "fuzz.log" );
   if( !first.parsed ) {
      return 0;
   }
   const std::string written = benchlog::to_log_string( first.doc );
   if( benchlog::detect_binary( written ) ) {
      return 0;
   }
   const benchlog::read_result second = benchlog::read_string( written, "fuzz.log" );
   if( !second.parsed || benchlog::to_log_string( second.doc ) != written ) {
      std::abort();
   }
   return 0;
}
