// What the tests share about their environment: scratch folders, and whether they
// run under AddressSanitizer (slower processes, meaningless peak memory).
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace benchlog::test {

#if defined( __SANITIZE_ADDRESS__ )
inline constexpr bool under_address_sanitizer = true;
#elif defined( __has_feature )
#if __has_feature( address_sanitizer )
inline constexpr bool under_address_sanitizer = true;
#else
inline constexpr bool under_address_sanitizer = false;
#endif
#else
inline constexpr bool under_address_sanitizer = false;
#endif

// A fresh folder, removed with everything in it (also what a test made read-only)
// at the end; each suite names its own (`struct temp_dir : temporary_folder`). In
// memory (/dev/shm) when asked and possible, for tests whose every commit syncs;
// otherwise in $TMPDIR (tests that need a real file system: chattr, full disks).
class temporary_folder {
public:
   enum class where { tmpdir, memory };

   explicit temporary_folder( const std::string& prefix, where w = where::tmpdir )
   {
      namespace fs = std::filesystem;
      const fs::path base = w == where::memory && fs::is_directory( "/dev/shm" ) ? fs::path( "/dev/shm" ) : fs::temp_directory_path();
      std::string pattern = ( base / ( prefix + "-XXXXXX" ) ).string();
      if( ::mkdtemp( pattern.data() ) == nullptr ) {
         throw std::runtime_error( "cannot create a folder " + pattern );
      }
      m_path = pattern;
   }
   ~temporary_folder()
   {
      namespace fs = std::filesystem;
      std::error_code ec;
      fs::permissions( m_path, fs::perms::owner_all, fs::perm_options::add, ec );
      fs::remove_all( m_path, ec );
   }
   temporary_folder( const temporary_folder& ) = delete;
   temporary_folder& operator=( const temporary_folder& ) = delete;

   const std::filesystem::path& path() const noexcept { return m_path; }
   std::filesystem::path operator/( const std::string& name ) const { return m_path / name; }

private:
   std::filesystem::path m_path;
};

}  // namespace benchlog::test
