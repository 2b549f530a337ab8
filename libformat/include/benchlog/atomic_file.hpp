// A file that appears whole or not at all, for every writer of benchlog (the
// commands, Python, the log writer, benchlog-produce, the database exports): a
// temporary file beside the target, synced, renamed over it, the directory synced.
#pragma once

#include <string>
#include <string_view>

namespace benchlog::detail {

// The mode a file written in place of `target` gets: the target's own when it is a
// regular file (as `cp` onto it keeps it), otherwise 0666 less the umask (as a shell
// redirection creates it). The umask is read from /proc (setting it to read it would
// race other threads), or by setting it where there is no /proc.
unsigned mode_for( const std::string& target );

class atomic_file {
public:
   // Creates ".NAME<tag>XXXXXX" beside `target` with mode_for( target ); ok() says
   // whether it could. `sqlite`: SQLite writes it, and its -journal, -wal and -shm
   // files go with it.
   explicit atomic_file( const std::string& target, const char* tag = ".tmp-", bool sqlite = false );
   // Removes the temporary file unless commit() renamed it.
   ~atomic_file();
   atomic_file( const atomic_file& ) = delete;
   atomic_file& operator=( const atomic_file& ) = delete;

   bool ok() const noexcept { return !m_path.empty(); }
   // "cannot create a file in DIR: reason", "cannot write TARGET: reason", ...
   const std::string& error() const noexcept { return m_error; }
   // The errno of the failure (for an OSError in Python), 0 when nothing failed.
   int error_number() const noexcept { return m_errno; }
   const std::string& target() const noexcept { return m_target; }
   // The temporary file: write it through write() or open it by name (an ofstream, SQLite).
   const std::string& path() const noexcept { return m_path; }

   // Appends to the temporary file; false (with error()) on failure.
   bool write( std::string_view data );
   // Durable before visible: fsync, rename over the target, fsync of the directory.
   // False (with error()) if a step failed; the temporary file is removed with this object.
   bool commit();

private:
   std::string m_target;
   std::string m_path;
   std::string m_error;
   int m_fd = -1;
   int m_errno = 0;
   bool m_sqlite = false;
};

}  // namespace benchlog::detail
