// Output files that appear whole or not at all: written to a temporary file
// beside the target and renamed over it on commit().
#pragma once

#include <fstream>
#include <iosfwd>
#include <string>

namespace benchlog::cli {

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
   std::string m_temp;
   std::ofstream m_file;
   std::ostream* m_out;
   bool m_ok = true;
   bool m_committed = false;
   std::string m_error;
};

}  // namespace benchlog::cli
