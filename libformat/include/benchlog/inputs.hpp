// What the front ends (commands, Python) accept as inputs: a directory stands for
// its *.log files, and a file that is not a text log is recognised from its first
// bytes, so that every front end says the same thing about it.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace benchlog {

// A file that is not a text log: what it is and what to do instead.
struct binary_input {
   std::string what;   // "an SQLite database"
   std::string hint;   // "try `benchlog info`" (empty when there is nothing better to do)
};

// From the first bytes of an input (4096 are enough): a known signature (SQLite,
// gzip, bzip2, xz, zstd, zip, PDF, PNG, ELF), or more than 1 byte in 16 that no text
// has (NUL and the other C0 controls but TAB, LF, VT, FF, CR, ESC). A text log with
// a stray NUL in a name is still read as a log (E217). std::nullopt: text.
std::optional< binary_input > detect_binary( std::string_view head ) noexcept;

// The same for a file (its first 4096 bytes); std::nullopt also when it cannot be read.
std::optional< binary_input > detect_binary_file( const std::string& path );

// "not a text log but an SQLite database: try `benchlog info`".
std::string describe( const binary_input& b );

// The inputs of a command line with each directory replaced by the regular files
// directly in it whose names end in ".log", sorted by name (bytewise), as a shell
// glob DIR/*.log gives them. Other arguments ("-", files, paths that do not exist)
// stay as they are, in order, for the reader to report.
struct expanded_inputs {
   std::vector< std::string > files;
   // One line per directory, for standard error: "DIR: 12 logs (its *.log files, sorted by name)".
   std::vector< std::string > notes;
   // Directories without a *.log file, or that cannot be listed, with why
   // ("DIR: no *.log file in this directory"): an I/O failure for the caller.
   std::vector< std::string > errors;
};
expanded_inputs input_files( const std::vector< std::string >& arguments );

}  // namespace benchlog
