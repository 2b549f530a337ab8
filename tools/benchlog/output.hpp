// Output files that appear whole or not at all: written to a detail::atomic_file
// (benchlog/atomic_file.hpp: beside the target, synced, renamed, the directory synced,
// the target's mode kept) that SIGINT removes.
#pragma once

#include <atomic>
#include <fstream>
#include <iosfwd>
#include <memory>
#include <string>

#include "benchlog/atomic_file.hpp"

namespace benchlog::cli {

// A temporary file that must not outlive an interrupted process: while this object
// lives, SIGINT, SIGTERM and SIGHUP first remove the file (with its SQLite -journal,
// -wal and -shm files when `sqlite`), then end the process as the signal would.
// (SIGKILL cannot be caught: such a file is named `.<target>.benchlog-XXXXXX` or
// `.<target>.tmp-XXXXXX` beside the target and may be deleted by hand.)
class removed_on_interrupt {
public:
   explicit removed_on_interrupt( const std::string& path, bool sqlite = false );
   ~removed_on_interrupt();
   removed_on_interrupt( const removed_on_interrupt& ) = delete;
   removed_on_interrupt& operator=( const removed_on_interrupt& ) = delete;

private:
   std::string m_paths[ 4 ];
   int m_slots[ 4 ] = { -1, -1, -1, -1 };
};

// While this object lives, the first SIGINT, SIGTERM or SIGHUP only sets flag() (the
// work stops at its next step and says what it did); a second one ends the process
// as removed_on_interrupt does. signal(): the first signal's number, 0 for none.
class stop_on_interrupt {
public:
   stop_on_interrupt();
   ~stop_on_interrupt();
   stop_on_interrupt( const stop_on_interrupt& ) = delete;
   stop_on_interrupt& operator=( const stop_on_interrupt& ) = delete;

   const std::atomic< bool >& flag() const noexcept;
   int signal() const noexcept;
};

class atomic_output {
public:
   // "-" writes to `standard_output` directly.
   atomic_output( const std::string& path, std::ostream& standard_output );
   ~atomic_output();
   atomic_output( const atomic_output& ) = delete;
   atomic_output& operator=( const atomic_output& ) = delete;

   bool ok() const noexcept { return m_ok; }
   const std::string& error() const noexcept { return m_error; }
   std::ostream& stream() noexcept;
   // Flushes, syncs and renames; false (with error()) if any step failed.
   bool commit();

private:
   std::string m_path;
   std::unique_ptr< detail::atomic_file > m_atomic;
   std::ofstream m_file;
   std::ostream* m_out;
   bool m_ok = true;
   std::string m_error;
   std::unique_ptr< removed_on_interrupt > m_guard;
};

}  // namespace benchlog::cli
