// benchlog._benchlog: the compiled core of the Python package benchlog (python/benchlog/).
#include <pybind11/pybind11.h>

#include <stdexcept>

#include "benchlog/atomic_file.hpp"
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

void write_file_atomically( const std::string& path, std::string_view data )
{
   // The CLI's rule (detail::atomic_file): synced, renamed, the directory synced, a
   // replaced file's mode kept.
   detail::atomic_file file( path );
   if( !file.ok() || !file.write( data ) || !file.commit() ) {
      throw std::runtime_error( file.error() );
   }
}

}  // namespace benchlog::python

PYBIND11_MODULE( _benchlog, m )
{
   m.doc() = "The compiled core of benchlog; import benchlog instead.";
   m.attr( "__version__" ) = BENCHLOG_VERSION;
   benchlog::python::bind_read( m );
   benchlog::python::bind_writer( m );
   benchlog::python::bind_merge( m );
   benchlog::python::bind_convert( m );
}
