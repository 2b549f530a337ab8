// Linked into every test program (tests/CMakeLists.txt): the program and every process it
// starts get a $TMPDIR of their own, and a test that leaves anything there fails (issue 25:
// a full ctest used to leave thousands of entries in /tmp). The folder is removed at the end
// either way, so a failing test leaves nothing behind.
#include <gtest/gtest.h>

#include <stdlib.h>

#include <filesystem>
#include <memory>
#include <string>

#include "temp_dir.hpp"

namespace {

class tmp_guard : public ::testing::Environment {
public:
   void SetUp() override
   {
      m_folder = std::make_unique< benchlog::test::temp_dir >( "benchlog-tests" );
      // As /tmp: a test may run a command as another user (tests/tools/errors_test.cpp).
      std::filesystem::permissions( m_folder->path(), std::filesystem::perms::all | std::filesystem::perms::sticky_bit );
      ::setenv( "TMPDIR", m_folder->string().c_str(), 1 );
   }
   void TearDown() override
   {
      std::string left;
      std::error_code ec;
      for( const auto& e : std::filesystem::directory_iterator( m_folder->path(), ec ) ) {
         left += " " + e.path().filename().string();
      }
      EXPECT_TRUE( left.empty() ) << "left in $TMPDIR (" << m_folder->string() << "):" << left;
      m_folder.reset();
   }

private:
   std::unique_ptr< benchlog::test::temp_dir > m_folder;
};

// gtest_main's RUN_ALL_TESTS sets up the environments registered before it.
[[maybe_unused]] ::testing::Environment* const guard = ::testing::AddGlobalTestEnvironment( new tmp_guard );

}  // namespace
