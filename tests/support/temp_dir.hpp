// The one temporary folder of the test suites: made fresh, removed with everything in it
// (also what a test made read-only) at the end, also when the test fails. A folder for
// the whole program (files made once for all its tests) is a temp_dir at namespace
// scope: made before the tests start, so outside the $TMPDIR that tmp_guard.cpp checks,
// and removed when the program ends.
#pragma once

#include <stdlib.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace benchlog::test {

class temp_dir {
public:
   // tmpdir: in $TMPDIR (tmp_guard.cpp gives every test program a folder of its own
   // there); memory: in /dev/shm when it exists, for tests whose every commit syncs.
   enum class where { tmpdir, memory };

   explicit temp_dir( const std::string& prefix = "benchlog-test", where w = where::tmpdir )
   {
      namespace fs = std::filesystem;
      fs::path base = fs::temp_directory_path();
      if( w == where::memory && fs::is_directory( "/dev/shm" ) ) {
         base = "/dev/shm";
      }
      std::string pattern = ( base / ( prefix + "-XXXXXX" ) ).string();
      if( ::mkdtemp( pattern.data() ) == nullptr ) {
         throw std::runtime_error( "cannot create a folder " + pattern );
      }
      m_path = pattern;
   }
   ~temp_dir() { remove_tree( m_path ); }
   temp_dir( const temp_dir& ) = delete;
   temp_dir& operator=( const temp_dir& ) = delete;

   const std::filesystem::path& path() const noexcept { return m_path; }
   operator const std::filesystem::path&() const noexcept { return m_path; }   // NOLINT: a folder is its path
   std::string string() const { return m_path.string(); }
   std::filesystem::path operator/( const std::filesystem::path& name ) const { return m_path / name; }

   // Removes a tree, first giving its owner back the rights a test took away.
   static void remove_tree( const std::filesystem::path& root ) noexcept
   {
      namespace fs = std::filesystem;
      std::error_code ec;
      if( fs::remove_all( root, ec ) != static_cast< std::uintmax_t >( -1 ) && !ec ) {
         return;
      }
      fs::permissions( root, fs::perms::owner_all, fs::perm_options::add, ec );
      for( auto i = fs::recursive_directory_iterator( root, fs::directory_options::skip_permission_denied, ec ); !ec && i != fs::recursive_directory_iterator(); i.increment( ec ) ) {
         if( i->is_directory( ec ) && !i->is_symlink( ec ) ) {
            fs::permissions( i->path(), fs::perms::owner_all, fs::perm_options::add, ec );
         }
      }
      fs::remove_all( root, ec );
   }

private:
   std::filesystem::path m_path;
};

// In memory when possible: for the suites whose every commit syncs.
struct memory_dir : temp_dir {
   explicit memory_dir( const std::string& prefix = "benchlog-test" ) : temp_dir( prefix, where::memory ) {}
};

}  // namespace benchlog::test
