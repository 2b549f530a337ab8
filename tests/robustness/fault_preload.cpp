// The fault VFS (fault_vfs.hpp) for a whole process, by LD_PRELOAD: the CLI's own
// code paths (merge --replace with its temporary file and rename, migrate) under
// injected I/O faults. BENCHLOG_FAULT holds the plan ("write:12:778:1", see
// parse_fault_plan; unset: count only); at exit the counts go to the file named by
// BENCHLOG_FAULT_COUNTS, as "write sync truncate read delete bytes injected".
#include <cstdio>
#include <cstdlib>

#include "fault_vfs.hpp"

namespace {

__attribute__( ( constructor ) ) void start_faults()
{
   benchlog::test::install_fault_vfs();
   benchlog::test::fault_plan plan;
   const char* spec = std::getenv( "BENCHLOG_FAULT" );
   if( spec != nullptr && !benchlog::test::parse_fault_plan( spec, plan ) ) {
      std::fprintf( stderr, "fault_preload: malformed BENCHLOG_FAULT '%s'\n", spec );
      std::abort();
   }
   benchlog::test::arm_faults( plan );
}

__attribute__( ( destructor ) ) void report_counts()
{
   const char* path = std::getenv( "BENCHLOG_FAULT_COUNTS" );
   if( path == nullptr ) {
      return;
   }
   const benchlog::test::fault_counts c = benchlog::test::current_fault_counts();
   if( std::FILE* f = std::fopen( path, "w" ) ) {
      std::fprintf( f, "%llu %llu %llu %llu %llu %llu %llu\n", static_cast< unsigned long long >( c.calls[ 0 ] ), static_cast< unsigned long long >( c.calls[ 1 ] ),
                    static_cast< unsigned long long >( c.calls[ 2 ] ), static_cast< unsigned long long >( c.calls[ 3 ] ), static_cast< unsigned long long >( c.calls[ 4 ] ),
                    static_cast< unsigned long long >( c.bytes_written ), static_cast< unsigned long long >( c.injected ) );
      std::fclose( f );
   }
}

}  // namespace
