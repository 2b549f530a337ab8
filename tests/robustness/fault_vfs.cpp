// The fault-injecting shim VFS (fault_vfs.hpp). Each file of the shim is the base
// VFS's file followed by a pointer to it; the io_methods forward to the base file
// after asking inject() whether this call is the one to fail.
#include "fault_vfs.hpp"

#include <sqlite3.h>

#include <cstdlib>
#include <cstring>
#include <mutex>

namespace benchlog::test {
namespace {

struct shim_file {
   sqlite3_file base;     // what SQLite sees: pMethods is the shim's
   sqlite3_file* real;    // the base VFS's file, in the same allocation, after this struct
};

sqlite3_vfs* base_vfs = nullptr;

std::mutex state_mutex;
bool armed = false;
fault_plan plan;
fault_counts counts;

int default_code( fault_op op )
{
   switch( op ) {
      case fault_op::write:
         return SQLITE_IOERR_WRITE;
      case fault_op::sync:
         return SQLITE_IOERR_FSYNC;
      case fault_op::truncate:
         return SQLITE_IOERR_TRUNCATE;
      case fault_op::read:
         return SQLITE_IOERR_READ;
      case fault_op::remove:
         return SQLITE_IOERR_DELETE;
   }
   return SQLITE_IOERR;
}

// Counts the call; the code to fail it with, or SQLITE_OK.
int inject( fault_op op )
{
   const std::lock_guard< std::mutex > lock( state_mutex );
   const std::uint64_t n = ++counts.calls[ int( op ) ];
   if( !armed || plan.op != op || plan.nth == 0 || n < plan.nth || ( n > plan.nth && !plan.sticky ) ) {
      return SQLITE_OK;
   }
   ++counts.injected;
   return plan.code != 0 ? plan.code : default_code( op );
}

sqlite3_file* real( sqlite3_file* f )
{
   return reinterpret_cast< shim_file* >( f )->real;
}

int shim_close( sqlite3_file* f )
{
   return real( f )->pMethods->xClose( real( f ) );
}

int shim_read( sqlite3_file* f, void* buffer, int amount, sqlite3_int64 offset )
{
   if( const int rc = inject( fault_op::read ); rc != SQLITE_OK ) {
      if( rc == SQLITE_IOERR_SHORT_READ ) {
         std::memset( buffer, 0, std::size_t( amount ) );   // SQLite requires the zero fill
      }
      return rc;
   }
   return real( f )->pMethods->xRead( real( f ), buffer, amount, offset );
}

int shim_write( sqlite3_file* f, const void* buffer, int amount, sqlite3_int64 offset )
{
   int rc = inject( fault_op::write );
   int allowed = amount;   // bytes to write before failing
   {
      const std::lock_guard< std::mutex > lock( state_mutex );
      if( armed && rc == SQLITE_OK && plan.write_budget != UINT64_MAX ) {
         const std::uint64_t left = counts.bytes_written >= plan.write_budget ? 0 : plan.write_budget - counts.bytes_written;
         if( left < std::uint64_t( amount ) ) {
            allowed = int( left );
            rc = SQLITE_FULL;
            ++counts.injected;
         }
      }
      else if( rc == SQLITE_FULL ) {
         allowed = amount / 2;
      }
      else if( rc != SQLITE_OK ) {
         allowed = 0;
      }
      counts.bytes_written += std::uint64_t( allowed );
   }
   if( allowed > 0 ) {
      const int written = real( f )->pMethods->xWrite( real( f ), buffer, allowed, offset );
      if( written != SQLITE_OK || rc == SQLITE_OK ) {
         return written;
      }
   }
   return rc;
}

int shim_truncate( sqlite3_file* f, sqlite3_int64 size )
{
   if( const int rc = inject( fault_op::truncate ); rc != SQLITE_OK ) {
      return rc;
   }
   return real( f )->pMethods->xTruncate( real( f ), size );
}

int shim_sync( sqlite3_file* f, int flags )
{
   if( const int rc = inject( fault_op::sync ); rc != SQLITE_OK ) {
      return rc;
   }
   return real( f )->pMethods->xSync( real( f ), flags );
}

int shim_file_size( sqlite3_file* f, sqlite3_int64* size )
{
   return real( f )->pMethods->xFileSize( real( f ), size );
}

int shim_lock( sqlite3_file* f, int level )
{
   return real( f )->pMethods->xLock( real( f ), level );
}

int shim_unlock( sqlite3_file* f, int level )
{
   return real( f )->pMethods->xUnlock( real( f ), level );
}

int shim_check_reserved_lock( sqlite3_file* f, int* out )
{
   return real( f )->pMethods->xCheckReservedLock( real( f ), out );
}

int shim_file_control( sqlite3_file* f, int op, void* arg )
{
   return real( f )->pMethods->xFileControl( real( f ), op, arg );
}

int shim_sector_size( sqlite3_file* f )
{
   return real( f )->pMethods->xSectorSize( real( f ) );
}

int shim_device_characteristics( sqlite3_file* f )
{
   return real( f )->pMethods->xDeviceCharacteristics( real( f ) );
}

// Version 2 (WAL index) and 3 (memory-mapped I/O), when the base file has them.
int shim_shm_map( sqlite3_file* f, int region, int size, int extend, void volatile** out )
{
   return real( f )->pMethods->iVersion >= 2 ? real( f )->pMethods->xShmMap( real( f ), region, size, extend, out ) : SQLITE_IOERR_SHMMAP;
}

int shim_shm_lock( sqlite3_file* f, int offset, int n, int flags )
{
   return real( f )->pMethods->iVersion >= 2 ? real( f )->pMethods->xShmLock( real( f ), offset, n, flags ) : SQLITE_IOERR_SHMLOCK;
}

void shim_shm_barrier( sqlite3_file* f )
{
   if( real( f )->pMethods->iVersion >= 2 ) {
      real( f )->pMethods->xShmBarrier( real( f ) );
   }
}

int shim_shm_unmap( sqlite3_file* f, int delete_flag )
{
   return real( f )->pMethods->iVersion >= 2 ? real( f )->pMethods->xShmUnmap( real( f ), delete_flag ) : SQLITE_OK;
}

// Memory-mapped reads would bypass xRead (and its faults): refused, SQLite falls back to xRead.
int shim_fetch( sqlite3_file*, sqlite3_int64, int, void** out )
{
   *out = nullptr;
   return SQLITE_OK;
}

int shim_unfetch( sqlite3_file*, sqlite3_int64, void* )
{
   return SQLITE_OK;
}

const sqlite3_io_methods shim_methods = {
   3,
   shim_close,
   shim_read,
   shim_write,
   shim_truncate,
   shim_sync,
   shim_file_size,
   shim_lock,
   shim_unlock,
   shim_check_reserved_lock,
   shim_file_control,
   shim_sector_size,
   shim_device_characteristics,
   shim_shm_map,
   shim_shm_lock,
   shim_shm_barrier,
   shim_shm_unmap,
   shim_fetch,
   shim_unfetch,
};

int shim_open( sqlite3_vfs*, sqlite3_filename name, sqlite3_file* f, int flags, int* out_flags )
{
   auto* file = reinterpret_cast< shim_file* >( f );
   file->real = reinterpret_cast< sqlite3_file* >( file + 1 );
   file->real->pMethods = nullptr;
   const int rc = base_vfs->xOpen( base_vfs, name, file->real, flags, out_flags );
   // SQLite calls xClose whenever pMethods is set, even after a failed xOpen.
   file->base.pMethods = file->real->pMethods != nullptr ? &shim_methods : nullptr;
   return rc;
}

int shim_delete( sqlite3_vfs*, const char* name, int sync_dir )
{
   if( const int rc = inject( fault_op::remove ); rc != SQLITE_OK ) {
      return rc;
   }
   return base_vfs->xDelete( base_vfs, name, sync_dir );
}

int shim_access( sqlite3_vfs*, const char* name, int flags, int* out )
{
   return base_vfs->xAccess( base_vfs, name, flags, out );
}

int shim_full_pathname( sqlite3_vfs*, const char* name, int size, char* out )
{
   return base_vfs->xFullPathname( base_vfs, name, size, out );
}

void* shim_dl_open( sqlite3_vfs*, const char* name )
{
   return base_vfs->xDlOpen( base_vfs, name );
}

void shim_dl_error( sqlite3_vfs*, int size, char* out )
{
   base_vfs->xDlError( base_vfs, size, out );
}

void ( *shim_dl_sym( sqlite3_vfs*, void* handle, const char* symbol ) )( void )
{
   return base_vfs->xDlSym( base_vfs, handle, symbol );
}

void shim_dl_close( sqlite3_vfs*, void* handle )
{
   base_vfs->xDlClose( base_vfs, handle );
}

int shim_randomness( sqlite3_vfs*, int size, char* out )
{
   return base_vfs->xRandomness( base_vfs, size, out );
}

int shim_sleep( sqlite3_vfs*, int microseconds )
{
   return base_vfs->xSleep( base_vfs, microseconds );
}

int shim_current_time( sqlite3_vfs*, double* out )
{
   return base_vfs->xCurrentTime( base_vfs, out );
}

int shim_get_last_error( sqlite3_vfs*, int size, char* out )
{
   return base_vfs->xGetLastError != nullptr ? base_vfs->xGetLastError( base_vfs, size, out ) : 0;
}

int shim_current_time_int64( sqlite3_vfs*, sqlite3_int64* out )
{
   return base_vfs->xCurrentTimeInt64( base_vfs, out );
}

sqlite3_vfs shim_vfs = {};

}  // namespace

const char* to_string( fault_op op ) noexcept
{
   switch( op ) {
      case fault_op::write:
         return "write";
      case fault_op::sync:
         return "sync";
      case fault_op::truncate:
         return "truncate";
      case fault_op::read:
         return "read";
      case fault_op::remove:
         return "delete";
   }
   return "?";
}

void install_fault_vfs()
{
   static const bool installed = [] {
      sqlite3_initialize();
      base_vfs = sqlite3_vfs_find( nullptr );
      if( base_vfs == nullptr || base_vfs->iVersion < 2 ) {
         std::abort();   // the unix VFS is version 3; the shim relies on xCurrentTimeInt64
      }
      shim_vfs.iVersion = 2;   // system-call overrides (version 3) are the base's business
      shim_vfs.szOsFile = int( sizeof( shim_file ) ) + base_vfs->szOsFile;
      shim_vfs.mxPathname = base_vfs->mxPathname;
      shim_vfs.zName = "benchlog-fault";
      shim_vfs.xOpen = shim_open;
      shim_vfs.xDelete = shim_delete;
      shim_vfs.xAccess = shim_access;
      shim_vfs.xFullPathname = shim_full_pathname;
      shim_vfs.xDlOpen = shim_dl_open;
      shim_vfs.xDlError = shim_dl_error;
      shim_vfs.xDlSym = shim_dl_sym;
      shim_vfs.xDlClose = shim_dl_close;
      shim_vfs.xRandomness = shim_randomness;
      shim_vfs.xSleep = shim_sleep;
      shim_vfs.xCurrentTime = shim_current_time;
      shim_vfs.xGetLastError = shim_get_last_error;
      shim_vfs.xCurrentTimeInt64 = shim_current_time_int64;
      return sqlite3_vfs_register( &shim_vfs, 1 ) == SQLITE_OK;
   }();
   if( !installed ) {
      std::abort();
   }
}

void arm_faults( const fault_plan& p )
{
   const std::lock_guard< std::mutex > lock( state_mutex );
   plan = p;
   counts = {};
   armed = true;
}

void disarm_faults()
{
   const std::lock_guard< std::mutex > lock( state_mutex );
   armed = false;
}

fault_counts current_fault_counts()
{
   const std::lock_guard< std::mutex > lock( state_mutex );
   return counts;
}

bool parse_fault_plan( const std::string& text, fault_plan& out )
{
   fault_plan p;
   const char* s = text.c_str();
   char* end = nullptr;
   if( text.rfind( "budget:", 0 ) == 0 ) {
      p.write_budget = std::strtoull( s + 7, &end, 10 );
      if( end == s + 7 || *end != '\0' ) {
         return false;
      }
      out = p;
      return true;
   }
   const std::size_t colon = text.find( ':' );
   if( colon == std::string::npos ) {
      return false;
   }
   const std::string op = text.substr( 0, colon );
   bool known = false;
   for( int i = 0; i < fault_op_count; ++i ) {
      if( op == to_string( fault_op( i ) ) ) {
         p.op = fault_op( i );
         known = true;
      }
   }
   if( !known ) {
      return false;
   }
   p.nth = std::strtoull( s + colon + 1, &end, 10 );
   if( *end != ':' ) {
      return false;
   }
   p.code = int( std::strtol( end + 1, &end, 10 ) );
   if( *end != ':' ) {
      return false;
   }
   p.sticky = std::strtol( end + 1, &end, 10 ) != 0;
   if( *end != '\0' ) {
      return false;
   }
   out = p;
   return true;
}

std::string format_fault_plan( const fault_plan& p )
{
   if( p.write_budget != UINT64_MAX ) {
      return "budget:" + std::to_string( p.write_budget );
   }
   return std::string( to_string( p.op ) ) + ":" + std::to_string( p.nth ) + ":" + std::to_string( p.code ) + ":" + ( p.sticky ? "1" : "0" );
}

}  // namespace benchlog::test
