// benchlog._benchlog: the compiled core of the Python package benchlog (python/benchlog/).
#include <pybind11/pybind11.h>

#include <cstring>
#include <stdexcept>

#include "benchlog/atomic_file.hpp"
#include "benchlog/error.hpp"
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
   // The CLI's rule (detail::atomic_file): synced, renamed, the directory synced, a
   // replaced file's mode kept.
   detail::atomic_file file( path );
   if( !file.ok() || !file.write( data ) || !file.commit() ) {
      throw os_error( file.error_number(), path );   // the target's name, as open(path, "w") gives it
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
      catch( const benchlog::error& e ) {
         // The one mapping of the libraries' kinds to Python: a bad argument ValueError,
         // an input that is not what was asked for benchlog.InvalidLogError (a ValueError
         // too), a file or database failure OSError.
         switch( e.error_kind() ) {
            case benchlog::error::kind::usage:
               PyErr_SetString( PyExc_ValueError, e.what() );
               break;
            case benchlog::error::kind::invalid:
               PyErr_SetObject( py::module_::import( "benchlog" ).attr( "InvalidLogError" ).ptr(), benchlog::python::text( e.what() ).ptr() );
               break;
            case benchlog::error::kind::io:
               PyErr_SetString( PyExc_OSError, e.what() );
               break;
         }
      }
   } );
   benchlog::python::bind_read( m );
   benchlog::python::bind_writer( m );
   benchlog::python::bind_merge( m );
   benchlog::python::bind_convert( m );
}
