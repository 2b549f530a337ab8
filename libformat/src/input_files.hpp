// Files the parser reads: a read-only mapping of a log, and the unlinked
// temporary file that standard input (or a CR-only log's LF copy) is spooled to.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace benchlog::detail {

// The whole file mapped read-only and its page table filled at once
// (MAP_POPULATE): one system call instead of a page fault per 64 KiB.
// Throws std::system_error when the file cannot be opened or mapped.
class mapped_file {
public:
   explicit mapped_file( const std::string& path );
   // The file open as `fd` (not closed here), e.g. a temp_file's.
   explicit mapped_file( int fd, const std::string& name );
   ~mapped_file();
   mapped_file( const mapped_file& ) = delete;
   mapped_file& operator=( const mapped_file& ) = delete;

   std::string_view text() const noexcept { return { m_data, m_size }; }

private:
   void map( int fd, const std::string& name );
   const char* m_data = nullptr;
   std::size_t m_size = 0;
};

// A temporary file in $TMPDIR (or /tmp), unlinked as soon as it is created so
// that no interrupt (SIGINT, SIGKILL) can leave it behind: it lives as long as
// its descriptor. fd < 0 when it could not be created (errno says why).
struct temp_file {
   explicit temp_file( const char* stem );
   ~temp_file();
   temp_file( const temp_file& ) = delete;
   temp_file& operator=( const temp_file& ) = delete;

   bool write( const char* data, std::size_t size );

   std::string path;   // the name it had, for messages only
   int fd = -1;
};

}  // namespace benchlog::detail
