// benchlog.convert(): `benchlog convert` through the same converters (json, csv,
// the writer), into a str or a file that appears whole or not at all.
#include <pybind11/stl.h>

#include <fstream>
#include <optional>
#include <sstream>

#include "benchlog/csv.hpp"
#include "benchlog/document.hpp"
#include "benchlog/json.hpp"
#include "benchlog/value.hpp"
#include "benchlog/validator.hpp"
#include "benchlog/writer.hpp"
#include "bindings.hpp"

namespace benchlog::python {

namespace {

struct converted {
   std::string output;
   std::vector< diagnostic > errors;   // the input is invalid: no output
};

bool input_is_json( const std::string& path )
{
   std::ifstream in( path, std::ios::binary );
   char head[ 4096 ];
   in.read( head, sizeof( head ) );
   return json::looks_like_json( std::string_view( head, std::size_t( in.gcount() ) ) );
}

std::vector< diagnostic > errors_of( const std::vector< diagnostic >& all )
{
   std::vector< diagnostic > out;
   for( const auto& d : all ) {
      if( d.is_error() ) {
         out.push_back( d );
      }
   }
   return out;
}

// The steps of commands/convert.cpp: a JSON input or a log written back as a log
// goes through a document; anything else streams through validator and converter.
converted run_convert( const std::string& input, const std::string& target, csv::table table, std::optional< nonfinite_form > form )
{
   converted out;
   std::optional< document > doc;
   if( input_is_json( input ) ) {
      json::read_result read = json::read_document_file( input );
      if( !read.ok() ) {
         out.errors = errors_of( read.diagnostics );
         return out;
      }
      doc = std::move( read.doc );
   }
   else if( target == "log" ) {
      read_result read = read_file( input );
      if( !read.report.valid() ) {
         out.errors = errors_of( read.report.diagnostics );
         return out;
      }
      doc = std::move( read.doc );
   }
   std::ostringstream text;
   std::unique_ptr< handler > converter;
   csv::writer* csv_writer = nullptr;
   if( target == "json" ) {
      converter = std::make_unique< json::document_writer >( text );
   }
   else if( target == "jsonl" ) {
      converter = std::make_unique< json::lines_writer >( text, form.value_or( nonfinite_form::null ) );
   }
   else if( target == "csv" ) {
      auto w = std::make_unique< csv::writer >( text, table, form.value_or( nonfinite_form::name ) );
      csv_writer = w.get();
      converter = std::move( w );
   }
   if( doc ) {
      if( target == "log" ) {
         write_log( *doc, text );
      }
      else {
         if( csv_writer != nullptr ) {
            csv_writer->plan( { &*doc } );
         }
         replay( *doc, *converter, input );
      }
   }
   else {
      validator check( input );
      tee_handler both( { &check, converter.get() } );
      const parse_result parsed = parse_file( input, both );
      const validation_report report = check.finish( parsed );
      if( !report.valid() ) {
         out.errors = errors_of( report.diagnostics );
         return out;
      }
   }
   out.output = std::move( text ).str();
   return out;
}

}  // namespace

void bind_convert( py::module_& m )
{
   m.def(
      "_convert",
      []( const py::handle& path, const std::string& to, const std::string& table_name, const py::handle& output, const std::optional< std::string >& nonfinite ) -> py::object {
         if( to != "json" && to != "jsonl" && to != "csv" && to != "log" ) {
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
         converted c;
         {
            py::gil_scoped_release unlocked;
            c = run_convert( input, to, *table, form );
            if( c.errors.empty() && target ) {
               write_file_atomically( *target, c.output );
            }
         }
         if( !c.errors.empty() ) {
            return to_python( c.errors );   // the Python side raises InvalidLogError
         }
         return target ? py::object( py::none() ) : py::object( text( c.output ) );
      },
      py::arg( "path" ), py::arg( "to" ), py::arg( "table" ), py::arg( "output" ), py::arg( "nonfinite" ),
      "The conversion behind benchlog.convert(): str, None (written) or the list of errors." );
}

}  // namespace benchlog::python
