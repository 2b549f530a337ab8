// benchlog._benchlog: the compiled core of the Python package benchlog (python/benchlog/).
#include <pybind11/pybind11.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

#include "bindings.hpp"

namespace benchlog::python {

py::str text( std::string_view s )
{
   PyObject* o = PyUnicode_DecodeUTF8( s.data(), Py_ssize_t( s.size() ), "surrogateescape" );
   if( o == nullptr ) {
      throw py::error_already_set();
   }
   return py::reinterpret_steal< py::str >( o );
}

std::string path_argument( const py::handle& path )
{
   // os.fspath() gives str or bytes; a str path with surrogates gives its bytes back.
   const py::object p = py::module_::import( "os" ).attr( "fsencode" )( path );
   return p.cast< std::string >();
}

os_error::os_error( int e, std::string f ) : std::runtime_error( f + ": " + std::strerror( e ) ), error( e ), file( std::move( f ) ) {}

void write_file_atomically( const std::string& path, std::string_view data )
{
   const std::filesystem::path target( path );
   const auto dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path( "." );
   std::string temp = ( dir / ( "." + target.filename().string() + ".tmp-XXXXXX" ) ).string();
   const int fd = ::mkstemp( temp.data() );
   if( fd < 0 ) {
      throw os_error( errno, path );   // the target's name, as open(path, "w") gives it
   }
   std::size_t done = 0;
   while( done < data.size() ) {
      const ssize_t n = ::write( fd, data.data() + done, data.size() - done );
      if( n < 0 && errno == EINTR ) {
         continue;
      }
      if( n <= 0 ) {
         const int error = n < 0 ? errno : EIO;
         ::close( fd );
         ::unlink( temp.c_str() );
         throw os_error( error, path );
      }
      done += std::size_t( n );
   }
   // Durable before visible; mkstemp's 0600 becomes what a new file would get.
   const mode_t mask = ::umask( 0 );
   ::umask( mask );
   const bool ok = ::fchmod( fd, 0666 & ~mask ) == 0 && ::fsync( fd ) == 0;
   if( ::close( fd ) != 0 || !ok || std::rename( temp.c_str(), path.c_str() ) != 0 ) {
      const int error = errno;   // rename onto a directory: EISDIR
      ::unlink( temp.c_str() );
      throw os_error( error, path );
   }
}

}  // namespace benchlog::python

PYBIND11_MODULE( _benchlog, m )
{
   namespace py = pybind11;
   m.doc() = "The compiled core of benchlog; import benchlog instead.";
   m.attr( "__version__" ) = BENCHLOG_VERSION;
   py::register_exception_translator( []( std::exception_ptr p ) {
      try {
         if( p ) {
            std::rethrow_exception( p );
         }
      }
      catch( const benchlog::python::os_error& e ) {
         // OSError(errno, strerror, filename) is constructed as the errno's subclass.
         PyObject* file = PyUnicode_DecodeFSDefaultAndSize( e.file.data(), Py_ssize_t( e.file.size() ) );
         PyObject* args = file == nullptr ? nullptr : Py_BuildValue( "(isN)", e.error, std::strerror( e.error ), file );
         if( args != nullptr ) {
            PyErr_SetObject( PyExc_OSError, args );
            Py_DECREF( args );
         }
      }
   } );
   benchlog::python::bind_read( m );
   benchlog::python::bind_writer( m );
   benchlog::python::bind_merge( m );
   benchlog::python::bind_convert( m );
}
