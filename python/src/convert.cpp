// benchlog.convert(): `benchlog convert` through the same library call (benchlog::convert),
// into a str or a file that appears whole or not at all.
#include <pybind11/stl.h>

#include <optional>
#include <sstream>

#include "benchlog/convert.hpp"
#include "bindings.hpp"

namespace benchlog::python {

void bind_convert( py::module_& m )
{
   m.def(
      "_convert",
      []( const py::handle& path, const std::string& to, const std::string& table_name, const py::handle& output, const std::optional< std::string >& nonfinite ) -> py::object {
         const std::optional< convert_format > format = convert_format_from_string( to );
         if( !format ) {
            throw py::value_error( "to= is 'json', 'jsonl', 'csv' or 'log', not '" + to + "'" );
         }
         const auto table = csv::table_from_string( table_name );
         if( !table ) {
            throw py::value_error( "table= is 'runs', 'progress', 'experiments' or 'planners', not '" + table_name + "'" );
         }
         std::optional< nonfinite_form > form;
         if( nonfinite ) {
            form = nonfinite_form_from_string( *nonfinite );
            if( !form ) {
               throw py::value_error( "nonfinite= is 'name', 'overflow' or 'null', not '" + *nonfinite + "'" );
            }
            if( to != "csv" && to != "jsonl" ) {
               throw py::value_error( "nonfinite= needs to='csv' or to='jsonl'" );
            }
         }
         const std::string input = path_argument( path );
         const std::optional< std::string > target = output.is_none() ? std::nullopt : std::optional< std::string >( path_argument( output ) );
         convert_options options;
         options.table = *table;
         options.nonfinite = form;
         std::ostringstream text;
         convert_result c;
         {
            py::gil_scoped_release unlocked;
            // The steps are benchlog::convert's (benchlog/convert.hpp), as `benchlog convert`'s.
            c = convert( input, *format, options, [ &text ]() -> std::ostream* { return &text; } );
            if( c.ok() && target ) {
               write_file_atomically( *target, text.str() );
            }
         }
         if( !c.diagnostics.empty() ) {
            return to_python( c.diagnostics );   // the Python side raises InvalidLogError
         }
         return target ? py::object( py::none() ) : py::object( benchlog::python::text( text.str() ) );
      },
      py::arg( "path" ), py::arg( "to" ), py::arg( "table" ), py::arg( "output" ), py::arg( "nonfinite" ),
      "The conversion behind benchlog.convert(): str, None (written) or the list of errors." );
}

}  // namespace benchlog::python
