// A power-cut simulator for one process (test only), loaded with LD_PRELOAD. It
// counts the I/O events on the files of one directory (BENCHLOG_CRASH_DIR) and at
// the chosen one stops the process (_exit 77) after leaving the disk as a power cut
// at that moment could leave it. Events, each counted after it happened:
//   - SQLite's xWrite, xSync and xTruncate, through a VFS layered over the default
//     one and registered as the default, so the connections of the code under test
//     (the CLI's, the Python module's) use it unchanged;
//   - write(), fsync(), fdatasync() of the other code on a regular file of the
//     directory, and rename(), unlink(), remove() of its names, and fsync() of the
//     directory itself (SQLite's own directory syncs included);
//   - the process's exit (after its output is flushed): a power cut right after the
//     command said it was done.
// The model (spec/robustness.md, "Power cuts"): a file's data is durable as of its
// last xSync/fsync/fdatasync (or the start), a directory's names as of its last
// fsync (or the start). At the crash, per BENCHLOG_CRASH_MODE:
//   drop  every unsynced write and name change is lost;
//   keep  everything written is on disk (a crash of the process alone);
//   torn  the directory is the synced or the current one (a coin), and each 512-byte
//         sector that differs from its synced content is, by BENCHLOG_CRASH_SEED,
//         the old sector, the new one, or the new one with its changed bytes zeroed;
//         the size is the synced or the current one.
// Blind spots: writes through stdio/iostreams (glibc calls its internal write, no
// event: their data counts as unsynced until the next fsync, which is seen);
// subdirectories; inode numbers reused within a run (tmpfs does not reuse them).
//
// BENCHLOG_CRASH_AT=N crashes after event N (0 or unset: never; the event after the
// last, at exit). BENCHLOG_CRASH_TRACE=file receives "events N" at exit, and, with
// BENCHLOG_CRASH_TARGET=db, the checkpoints of that database: "snap J EVENT" (a copy
// of the database in file.J once a transaction on it committed, i.e. SQLite deleted
// its journal, or a rename put a new file in its place) and "durable J EVENT" (when
// a rename became durable: the directory was synced).
#include <dlfcn.h>
#include <fcntl.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <string>

namespace {

enum class mode { drop, keep, torn };

struct settings {
   std::string dir;      // the directory watched, absolute, no trailing '/'
   std::uint64_t at = 0;
   mode how = mode::drop;
   std::uint64_t seed = 1;
   std::string trace;
   std::string target;
};

// The simulator's state, made on first use and never destroyed: the constructor
// below may run before this file's dynamic initialisers, the destructor after them.
struct world {
   settings cfg;
   std::recursive_mutex lock;
   std::map< ino_t, std::string > synced;     // inode -> its content at its last sync
   std::map< ino_t, std::string > unlinked;   // inode -> its content when its last name went
   std::map< std::string, ino_t > durable;    // name -> inode at the last directory sync
};

world& the_world()
{
   static world* w = new world;
   return *w;
}

bool active = false;           // constant-initialised, like the counters
thread_local int inside = 0;   // our own file operations are not events
std::uint64_t events = 0;
int snaps = 0;
int pending_durable = -1;      // a snapshot made by rename, durable at the next directory sync

struct guard {
   guard() { ++inside; }
   ~guard() { --inside; }
};

template< class F >
F next( const char* name )
{
   return reinterpret_cast< F >( dlsym( RTLD_NEXT, name ) );
}

std::string slurp( const std::string& path )
{
   std::ifstream in( path, std::ios::binary );
   std::ostringstream s;
   s << in.rdbuf();
   return s.str();
}

std::string absolute( const char* path )
{
   if( path == nullptr ) {
      return {};
   }
   if( path[ 0 ] == '/' ) {
      return path;
   }
   char cwd[ 4096 ];
   return std::string( getcwd( cwd, sizeof cwd ) != nullptr ? cwd : "." ) + "/" + path;
}

// The name in the watched directory, or "" when the path is elsewhere.
std::string name_in_dir( const std::string& path )
{
   const std::size_t slash = path.rfind( '/' );
   if( slash == std::string::npos || path.compare( 0, slash, the_world().cfg.dir ) != 0 || slash != the_world().cfg.dir.size() ) {
      return {};
   }
   return path.substr( slash + 1 );
}

std::string fd_path( int fd )
{
   char link[ 64 ];
   std::snprintf( link, sizeof link, "/proc/self/fd/%d", fd );
   char buf[ 4096 ];
   const ssize_t n = readlink( link, buf, sizeof buf - 1 );
   return n > 0 ? std::string( buf, std::size_t( n ) ) : std::string();
}

std::map< std::string, ino_t > listing()
{
   std::map< std::string, ino_t > out;
   if( DIR* d = opendir( the_world().cfg.dir.c_str() ) ) {
      while( const dirent* e = readdir( d ) ) {
         struct stat st{};
         const std::string p = the_world().cfg.dir + "/" + e->d_name;
         if( ::stat( p.c_str(), &st ) == 0 && S_ISREG( st.st_mode ) ) {
            out[ e->d_name ] = st.st_ino;
         }
      }
      closedir( d );
   }
   return out;
}

ino_t inode_of( const std::string& path )
{
   struct stat st{};
   return ::stat( path.c_str(), &st ) == 0 ? st.st_ino : 0;
}

void note( const std::string& line )
{
   if( !the_world().cfg.trace.empty() ) {
      std::ofstream( the_world().cfg.trace, std::ios::app ) << line << '\n';
   }
}

// A copy of the target as the checkpoint just reached; it becomes durable later
// (x_delete, directory_synced).
void snapshot_target()
{
   const int j = ++snaps;
   std::ofstream( the_world().cfg.trace + "." + std::to_string( j ), std::ios::binary ) << slurp( the_world().cfg.target );
   note( "snap " + std::to_string( j ) + " " + std::to_string( events + 1 ) );   // the event that follows
   pending_durable = j;
}

// The content a power cut leaves of an inode whose the_world().synced content is `old` and
// whose current content is `now`.
std::string after_cut( const std::string& old, const std::string& now, std::mt19937_64& rng )
{
   if( the_world().cfg.how == mode::drop ) {
      return old;
   }
   if( the_world().cfg.how == mode::keep ) {
      return now;
   }
   const std::size_t size = rng() % 2 == 0 ? old.size() : now.size();
   std::string out( size, '\0' );
   for( std::size_t at = 0; at < size; at += 512 ) {
      const std::size_t n = std::min< std::size_t >( 512, size - at );
      std::string a = at < old.size() ? old.substr( at, n ) : std::string();
      std::string b = at < now.size() ? now.substr( at, n ) : std::string();
      a.resize( n, '\0' );
      b.resize( n, '\0' );
      std::string chosen = a;
      if( a != b ) {
         switch( rng() % 3 ) {
            case 0:
               break;
            case 1:
               chosen = b;
               break;
            default:   // the sector half-written: what changed is zeros (what did not stays, SQLite's powersafe overwrite)
               for( std::size_t i = 0; i < n; ++i ) {
                  chosen[ i ] = a[ i ] == b[ i ] ? a[ i ] : '\0';
               }
         }
      }
      out.replace( at, n, chosen );
   }
   return out;
}

[[noreturn]] void power_cut()
{
   const guard g;
   std::mt19937_64 rng( the_world().cfg.seed * 1000003u + events );
   const std::map< std::string, ino_t > now = listing();
   std::map< ino_t, std::string > current = the_world().unlinked;
   for( const auto& [ name, ino ] : now ) {
      current[ ino ] = slurp( the_world().cfg.dir + "/" + name );
   }
   const bool synced_names = the_world().cfg.how == mode::drop || ( the_world().cfg.how == mode::torn && rng() % 2 == 0 );
   const std::map< std::string, ino_t >& names = synced_names ? the_world().durable : now;
   std::map< std::string, std::string > files;
   for( const auto& [ name, ino ] : names ) {
      const auto s = the_world().synced.find( ino );
      const auto c = current.find( ino );
      const std::string old = s != the_world().synced.end() ? s->second : std::string();
      files[ name ] = after_cut( old, c != current.end() ? c->second : old, rng );
   }
   for( const auto& [ name, ino ] : now ) {
      ::unlink( ( the_world().cfg.dir + "/" + name ).c_str() );
   }
   for( const auto& [ name, content ] : files ) {
      std::ofstream( the_world().cfg.dir + "/" + name, std::ios::binary | std::ios::trunc ) << content;
   }
   _exit( 77 );
}

// Counts an event that has happened; the crash if it is the chosen one.
void event()
{
   if( ++events == the_world().cfg.at ) {
      power_cut();
   }
}

void data_synced( const std::string& path )
{
   if( const ino_t ino = inode_of( path ) ) {
      the_world().synced[ ino ] = slurp( path );
   }
}

void directory_synced()
{
   the_world().durable = listing();
   if( pending_durable > 0 ) {
      note( "durable " + std::to_string( pending_durable ) + " " + std::to_string( events + 1 ) );   // the event that follows
      pending_durable = -1;
   }
}

// Before a name goes: the content of its inode if no other name keeps it.
void name_goes( const std::string& path )
{
   struct stat st{};
   if( ::stat( path.c_str(), &st ) == 0 && S_ISREG( st.st_mode ) && st.st_nlink == 1 ) {
      the_world().unlinked[ st.st_ino ] = slurp( path );
   }
}

// ---- the VFS ---------------------------------------------------------------

struct shim_file {
   sqlite3_file base;
   sqlite3_file* real;
   char path[ 1024 ];   // "" when not in the watched directory
};

sqlite3_vfs* base_vfs = nullptr;
sqlite3_vfs shim_vfs = {};

sqlite3_file* real( sqlite3_file* f )
{
   return reinterpret_cast< shim_file* >( f )->real;
}

bool watched( sqlite3_file* f )
{
   return active && reinterpret_cast< shim_file* >( f )->path[ 0 ] != '\0';
}

struct in_vfs {
   in_vfs() { the_world().lock.lock(); ++inside; }
   ~in_vfs() { --inside; the_world().lock.unlock(); }
};

int x_close( sqlite3_file* f ) { return real( f )->pMethods->xClose( real( f ) ); }
int x_read( sqlite3_file* f, void* b, int n, sqlite3_int64 o ) { return real( f )->pMethods->xRead( real( f ), b, n, o ); }

int x_write( sqlite3_file* f, const void* b, int n, sqlite3_int64 o )
{
   const in_vfs g;
   const int rc = real( f )->pMethods->xWrite( real( f ), b, n, o );
   if( watched( f ) ) {
      event();
   }
   return rc;
}

int x_truncate( sqlite3_file* f, sqlite3_int64 size )
{
   const in_vfs g;
   const int rc = real( f )->pMethods->xTruncate( real( f ), size );
   if( watched( f ) ) {
      event();
   }
   return rc;
}

int x_sync( sqlite3_file* f, int flags )
{
   const in_vfs g;
   const int rc = real( f )->pMethods->xSync( real( f ), flags );   // a directory sync in it reaches fsync() below
   if( watched( f ) ) {
      if( rc == SQLITE_OK ) {
         data_synced( reinterpret_cast< shim_file* >( f )->path );
      }
      event();
   }
   return rc;
}

int x_file_size( sqlite3_file* f, sqlite3_int64* s ) { return real( f )->pMethods->xFileSize( real( f ), s ); }
int x_lock( sqlite3_file* f, int l ) { return real( f )->pMethods->xLock( real( f ), l ); }
int x_unlock( sqlite3_file* f, int l ) { return real( f )->pMethods->xUnlock( real( f ), l ); }
int x_check_reserved_lock( sqlite3_file* f, int* o ) { return real( f )->pMethods->xCheckReservedLock( real( f ), o ); }
int x_file_control( sqlite3_file* f, int op, void* a ) { return real( f )->pMethods->xFileControl( real( f ), op, a ); }
int x_sector_size( sqlite3_file* f ) { return real( f )->pMethods->xSectorSize( real( f ) ); }
int x_device_characteristics( sqlite3_file* f ) { return real( f )->pMethods->xDeviceCharacteristics( real( f ) ); }
int x_shm_map( sqlite3_file* f, int r, int s, int e, void volatile** o ) { return real( f )->pMethods->xShmMap( real( f ), r, s, e, o ); }
int x_shm_lock( sqlite3_file* f, int o, int n, int fl ) { return real( f )->pMethods->xShmLock( real( f ), o, n, fl ); }
void x_shm_barrier( sqlite3_file* f ) { real( f )->pMethods->xShmBarrier( real( f ) ); }
int x_shm_unmap( sqlite3_file* f, int d ) { return real( f )->pMethods->xShmUnmap( real( f ), d ); }
// Memory-mapped writes would bypass xWrite: refused, SQLite falls back to xRead.
int x_fetch( sqlite3_file*, sqlite3_int64, int, void** out ) { *out = nullptr; return SQLITE_OK; }
int x_unfetch( sqlite3_file*, sqlite3_int64, void* ) { return SQLITE_OK; }

const sqlite3_io_methods methods = { 3, x_close, x_read, x_write, x_truncate, x_sync, x_file_size, x_lock, x_unlock, x_check_reserved_lock, x_file_control,
                                     x_sector_size, x_device_characteristics, x_shm_map, x_shm_lock, x_shm_barrier, x_shm_unmap, x_fetch, x_unfetch };

int x_open( sqlite3_vfs*, sqlite3_filename name, sqlite3_file* f, int flags, int* out_flags )
{
   auto* file = reinterpret_cast< shim_file* >( f );
   file->real = reinterpret_cast< sqlite3_file* >( file + 1 );
   file->real->pMethods = nullptr;
   file->path[ 0 ] = '\0';
   if( name != nullptr ) {
      const std::string full = absolute( name );
      if( !name_in_dir( full ).empty() && full.size() < sizeof file->path ) {
         std::strcpy( file->path, full.c_str() );
      }
   }
   const int rc = base_vfs->xOpen( base_vfs, name, file->real, flags, out_flags );
   file->base.pMethods = file->real->pMethods != nullptr ? &methods : nullptr;
   return rc;
}

// Reaches unlink() below, and fsync() of the directory when SQLite syncs it. A
// commit in DELETE journal mode has finished when this returns: from then on it must
// survive (with synchronous = FULL it need not have synced the directory).
int x_delete( sqlite3_vfs*, const char* n, int s )
{
   const int rc = base_vfs->xDelete( base_vfs, n, s );
   const std::lock_guard< std::recursive_mutex > l( the_world().lock );
   if( active && rc == SQLITE_OK && pending_durable > 0 && !the_world().cfg.target.empty() && absolute( n ) == the_world().cfg.target + "-journal" ) {
      note( "durable " + std::to_string( pending_durable ) + " " + std::to_string( events + 1 ) );   // the event that follows
      pending_durable = -1;
   }
   return rc;
}
int x_access( sqlite3_vfs*, const char* n, int fl, int* o ) { return base_vfs->xAccess( base_vfs, n, fl, o ); }
int x_full_pathname( sqlite3_vfs*, const char* n, int s, char* o ) { return base_vfs->xFullPathname( base_vfs, n, s, o ); }
void* x_dl_open( sqlite3_vfs*, const char* n ) { return base_vfs->xDlOpen( base_vfs, n ); }
void x_dl_error( sqlite3_vfs*, int s, char* o ) { base_vfs->xDlError( base_vfs, s, o ); }
void ( *x_dl_sym( sqlite3_vfs*, void* h, const char* s ) )( void ) { return base_vfs->xDlSym( base_vfs, h, s ); }
void x_dl_close( sqlite3_vfs*, void* h ) { base_vfs->xDlClose( base_vfs, h ); }
int x_randomness( sqlite3_vfs*, int s, char* o ) { return base_vfs->xRandomness( base_vfs, s, o ); }
int x_sleep( sqlite3_vfs*, int us ) { return base_vfs->xSleep( base_vfs, us ); }
int x_current_time( sqlite3_vfs*, double* o ) { return base_vfs->xCurrentTime( base_vfs, o ); }
int x_get_last_error( sqlite3_vfs*, int s, char* o ) { return base_vfs->xGetLastError != nullptr ? base_vfs->xGetLastError( base_vfs, s, o ) : 0; }
int x_current_time_int64( sqlite3_vfs*, sqlite3_int64* o ) { return base_vfs->xCurrentTimeInt64( base_vfs, o ); }

void install_vfs()
{
   sqlite3_initialize();
   base_vfs = sqlite3_vfs_find( nullptr );
   if( base_vfs == nullptr || base_vfs->iVersion < 2 ) {
      std::abort();
   }
   shim_vfs.iVersion = 2;
   shim_vfs.szOsFile = int( sizeof( shim_file ) ) + base_vfs->szOsFile;
   shim_vfs.mxPathname = base_vfs->mxPathname;
   shim_vfs.zName = "benchlog-crash";
   shim_vfs.xOpen = x_open;
   shim_vfs.xDelete = x_delete;
   shim_vfs.xAccess = x_access;
   shim_vfs.xFullPathname = x_full_pathname;
   shim_vfs.xDlOpen = x_dl_open;
   shim_vfs.xDlError = x_dl_error;
   shim_vfs.xDlSym = x_dl_sym;
   shim_vfs.xDlClose = x_dl_close;
   shim_vfs.xRandomness = x_randomness;
   shim_vfs.xSleep = x_sleep;
   shim_vfs.xCurrentTime = x_current_time;
   shim_vfs.xGetLastError = x_get_last_error;
   shim_vfs.xCurrentTimeInt64 = x_current_time_int64;
   if( sqlite3_vfs_register( &shim_vfs, 1 ) != SQLITE_OK ) {
      std::abort();
   }
}

__attribute__( ( constructor ) ) void start()
{
   const char* dir = std::getenv( "BENCHLOG_CRASH_DIR" );
   if( dir == nullptr || *dir == '\0' ) {
      return;
   }
   const guard g;
   the_world().cfg.dir = dir;
   while( the_world().cfg.dir.size() > 1 && the_world().cfg.dir.back() == '/' ) {
      the_world().cfg.dir.pop_back();
   }
   if( const char* at = std::getenv( "BENCHLOG_CRASH_AT" ) ) {
      the_world().cfg.at = std::strtoull( at, nullptr, 10 );
   }
   if( const char* m = std::getenv( "BENCHLOG_CRASH_MODE" ) ) {
      the_world().cfg.how = std::strcmp( m, "keep" ) == 0 ? mode::keep : std::strcmp( m, "torn" ) == 0 ? mode::torn : mode::drop;
   }
   if( const char* s = std::getenv( "BENCHLOG_CRASH_SEED" ) ) {
      the_world().cfg.seed = std::strtoull( s, nullptr, 10 );
   }
   if( const char* t = std::getenv( "BENCHLOG_CRASH_TRACE" ) ) {
      the_world().cfg.trace = t;
   }
   if( const char* t = std::getenv( "BENCHLOG_CRASH_TARGET" ) ) {
      the_world().cfg.target = absolute( t );
   }
   the_world().durable = listing();
   for( const auto& [ name, ino ] : the_world().durable ) {
      the_world().synced[ ino ] = slurp( the_world().cfg.dir + "/" + name );
   }
   install_vfs();
   active = true;
}

__attribute__( ( destructor ) ) void finish()
{
   if( !active ) {
      return;
   }
   std::cout.flush();
   std::cerr.flush();
   std::fflush( nullptr );
   const std::lock_guard< std::recursive_mutex > l( the_world().lock );
   note( "events " + std::to_string( events ) );
   if( the_world().cfg.at != 0 && the_world().cfg.at == events + 1 ) {
      events += 1;
      power_cut();
   }
}

}  // namespace

// ---- the C library's calls, for the code that writes files without SQLite ----

extern "C" {

ssize_t write( int fd, const void* buffer, size_t n )
{
   static const auto real_write = next< ssize_t ( * )( int, const void*, size_t ) >( "write" );
   const ssize_t rc = real_write( fd, buffer, n );
   if( active && inside == 0 && fd > 2 ) {
      const std::lock_guard< std::recursive_mutex > l( the_world().lock );
      const guard g;
      if( !name_in_dir( fd_path( fd ) ).empty() ) {
         event();
      }
   }
   return rc;
}

static int synced_fd( int fd, int rc )
{
   const std::lock_guard< std::recursive_mutex > l( the_world().lock );
   const guard g;
   struct stat st{};
   if( rc != 0 || ::fstat( fd, &st ) != 0 ) {
      return rc;
   }
   const std::string path = fd_path( fd );
   if( S_ISDIR( st.st_mode ) && path == the_world().cfg.dir ) {
      directory_synced();
      if( inside == 1 ) {   // SQLite's own directory syncs are part of its xSync event
         event();
      }
   }
   else if( S_ISREG( st.st_mode ) && inside == 1 && !name_in_dir( path ).empty() ) {
      data_synced( path );
      event();
   }
   return rc;
}

int fsync( int fd )
{
   static const auto real_fsync = next< int ( * )( int ) >( "fsync" );
   const int rc = real_fsync( fd );
   return active ? synced_fd( fd, rc ) : rc;
}

int fdatasync( int fd )
{
   static const auto real_fdatasync = next< int ( * )( int ) >( "fdatasync" );
   const int rc = real_fdatasync( fd );
   return active ? synced_fd( fd, rc ) : rc;
}

int rename( const char* from, const char* to )
{
   static const auto real_rename = next< int ( * )( const char*, const char* ) >( "rename" );
   if( !active || inside != 0 ) {
      return real_rename( from, to );
   }
   const std::lock_guard< std::recursive_mutex > l( the_world().lock );
   const guard g;
   const std::string target = absolute( to );
   const bool ours = !name_in_dir( target ).empty();
   if( ours ) {
      name_goes( target );
   }
   const int rc = real_rename( from, to );
   if( ours ) {
      if( rc == 0 && !the_world().cfg.target.empty() && target == the_world().cfg.target ) {
         snapshot_target();
      }
      event();
   }
   return rc;
}

static int removing( const char* path, int ( *real_call )( const char* ) )
{
   if( !active || inside != 0 ) {
      return real_call( path );
   }
   const std::lock_guard< std::recursive_mutex > l( the_world().lock );
   const guard g;
   const std::string full = absolute( path );
   const bool ours = !name_in_dir( full ).empty();
   if( ours ) {
      name_goes( full );
   }
   const int rc = real_call( path );
   if( ours ) {
      // DELETE journal mode: the transaction is committed once its journal is gone
      // (and finished when xDelete returns, see x_delete).
      if( rc == 0 && !the_world().cfg.target.empty() && full == the_world().cfg.target + "-journal" ) {
         snapshot_target();
      }
      event();
   }
   return rc;
}

int unlink( const char* path )
{
   static const auto real_unlink = next< int ( * )( const char* ) >( "unlink" );
   return removing( path, real_unlink );
}

int remove( const char* path )
{
   static const auto real_remove = next< int ( * )( const char* ) >( "remove" );
   return removing( path, real_remove );
}

}  // extern "C"
