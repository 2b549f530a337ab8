// The files a merge reads a log from: a file is hashed ahead when its bytes are not
// the parser's (lone CR line ends), standard input goes through a temporary file,
// and a mapped log's pages can be dropped behind the parser.
#pragma once

#include <string>
#include <string_view>

#include "messages.hpp"

namespace benchlog::storage::detail {

// True when `input` lies in a file mapping: then its pages may be dropped from
// this process (MADV_DONTNEED) behind the parser and read again on demand.
bool in_file_mapping( std::string_view input );

// SHA-256 and size of a file, read (not mapped) so that it leaves the resident set alone.
bool hash_file( const std::string& path, hash_message& out );

// True when the file's first line ends with a lone CR: the parser then reads a copy
// with LF line ends (spec/format.md), so the log's hash must come from the file.
bool cr_line_ends( const std::string& path );

// Standard input, copied to a temporary file that is unlinked when this goes.
struct spooled_stdin {
   std::string path;
   spooled_stdin() = default;
   spooled_stdin( const spooled_stdin& ) = delete;
   spooled_stdin& operator=( const spooled_stdin& ) = delete;
   ~spooled_stdin();
};

// Copies standard input to a new temporary file while hashing it.
bool spool_stdin( spooled_stdin& spool, hash_message& out );

}  // namespace benchlog::storage::detail
