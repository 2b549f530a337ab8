// validate(), read() and the core of benchlog.Log.
#include <pybind11/stl.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "benchlog/document.hpp"
#include "benchlog/json.hpp"
#include "benchlog/validator.hpp"
#include "benchlog/value.hpp"
#include "bindings.hpp"
#include "tables.hpp"

namespace benchlog::python {

std::string plural( std::size_t n, const char* word )
{
   return std::to_string( n ) + " " + word + ( n == 1 ? "" : "s" );
}

namespace {

struct py_diagnostic {
   std::string file;
   std::size_t line = 0;
   std::size_t column = 0;
   std::string severity;
   std::string code;
   std::string message;
};

struct py_report {
   std::string file;
   bool valid = false;
   std::string dialect;
   py::list diagnostics;
   py::list errors;     // the diagnostics of severity "error"
   py::list warnings;
   std::size_t error_count = 0;   // all of them, also those beyond the 1000 kept
   std::size_t warning_count = 0;
   std::size_t dropped = 0;
   std::size_t planners = 0;
   std::size_t runs = 0;
};

py_report report_of( const validation_report& r )
{
   py_report out;
   out.file = nlohmann::json( r.file ).dump( -1, ' ', false, nlohmann::json::error_handler_t::replace );
   out.file = nlohmann::json::parse( out.file ).get< std::string >();
   out.valid = r.valid();
   out.dialect = to_string( r.detected );
   out.diagnostics = python::to_python( r.diagnostics );
   for( std::size_t k = 0; k < r.diagnostics.size(); ++k ) {
      if( r.diagnostics[ k ].is_error() ) {
         out.errors.append( out.diagnostics[ k ] );
      }
      else if( r.diagnostics[ k ].level == severity::warning ) {
         out.warnings.append( out.diagnostics[ k ] );
      }
   }
   out.error_count = r.errors;
   out.warning_count = r.warnings;
   out.dropped = r.dropped;
   out.planners = r.planners;
   out.runs = r.runs;
   return out;
}

validate_options options_for( const std::optional< std::string >& dialect_name, bool strict )
{
   validate_options options;
   options.strict = strict;
   if( dialect_name ) {
      options.force_dialect = dialect_from_string( *dialect_name );
      if( !options.force_dialect || *options.force_dialect == dialect::unknown ) {
         throw py::value_error( "unknown dialect '" + *dialect_name + "'" );
      }
   }
   return options;
}

// A log given as bytes (its content) or as a path.
struct source {
   std::string path;
   std::string content;
   bool in_memory = false;
};

source source_of( const py::handle& s )
{
   source out;
   if( PyBytes_Check( s.ptr() ) || PyByteArray_Check( s.ptr() ) || PyMemoryView_Check( s.ptr() ) ) {
      PyObject* b = PyBytes_FromObject( s.ptr() );
      if( b == nullptr ) {
         throw py::error_already_set();
      }
      out.content = std::string( py::reinterpret_steal< py::bytes >( b ) );
      out.path = "<bytes>";
      out.in_memory = true;
      return out;
   }
   out.path = path_argument( s );
   return out;
}

// The typed value of an experiment property (by its declared type) or a parameter.
py::object typed( std::string_view cell, value_kind kind )
{
   const typed_value v = interpret( cell, kind );
   switch( v.t ) {
      case typed_value::tag::missing:
         return py::none();
      case typed_value::tag::boolean:
         return py::bool_( v.b );
      case typed_value::tag::integer:
         return py::int_( v.i );
      case typed_value::tag::real:
         return py::float_( v.r );
      case typed_value::tag::nan:
         return py::float_( std::numeric_limits< double >::quiet_NaN() );
      case typed_value::tag::pos_inf:
         return py::float_( HUGE_VAL );
      case typed_value::tag::neg_inf:
         return py::float_( -HUGE_VAL );
      default:
         return text( cell );
   }
}

// A parsed, valid log: the document, shared with the tables built from it.
class log_core {
public:
   log_core( std::shared_ptr< const document > doc, std::string file ) : m_doc( std::move( doc ) ), m_file( std::move( file ) ) {}

   const document& doc() const { return *m_doc; }
   const std::string& file() const { return m_file; }

   py::list table( const std::string& name ) const
   {
      const auto which = csv::table_from_string( name );
      if( !which ) {
         throw py::value_error( "unknown table '" + name + "' (runs, progress, experiments, planners)" );
      }
      std::vector< column > columns;
      {
         py::gil_scoped_release unlocked;
         columns = build_table( *m_doc, *which );
      }
      return to_python( std::move( columns ) );
   }

   std::string to_json() const
   {
      py::gil_scoped_release unlocked;
      return json::to_json_string( *m_doc );
   }

   // name, properties, planners (name, parameters, run_properties, progress_properties, runs).
   py::dict experiment() const
   {
      const preamble& pre = m_doc->pre;
      py::dict properties;
      for( const auto& p : pre.experiment_properties ) {
         const value_kind kind = kind_of_type( p.type );
         py::object value = typed( p.value, kind );
         const enum_decl* e = kind == value_kind::enum_index ? enum_named( *m_doc, p.name ) : nullptr;
         if( e != nullptr && py::isinstance< py::int_ >( value ) ) {
            const auto i = value.cast< long long >();
            if( i >= 0 && std::size_t( i ) < e->values.size() ) {
               value = text( e->values[ std::size_t( i ) ] );   // an ENUM by its description, as in the DataFrames
            }
         }
         properties[ text( p.name ) ] = value;
      }
      py::list planners;
      for( const auto& p : m_doc->planners ) {
         py::dict parameters;
         for( const auto& c : p.header.common ) {
            parameters[ text( c.name ) ] = typed( c.value, parameter_kind( c.value ) );
         }
         py::dict run_properties;
         for( const auto& d : p.header.properties ) {
            run_properties[ text( d.name ) ] = text( d.type );
         }
         py::dict progress_properties;
         if( p.progress ) {
            for( const auto& d : p.progress->header.properties ) {
               progress_properties[ text( d.name ) ] = text( d.type );
            }
         }
         py::dict planner;
         planner[ "name" ] = text( p.header.name.value );
         planner[ "parameters" ] = parameters;
         planner[ "run_properties" ] = run_properties;
         planner[ "progress_properties" ] = progress_properties;
         planner[ "runs" ] = p.runs.size();
         planners.append( planner );
      }
      py::dict out;
      out[ "name" ] = text( pre.experiment.value );
      out[ "properties" ] = properties;
      out[ "planners" ] = planners;
      out[ "dialect" ] = to_string( m_doc->detected );
      return out;
   }

private:
   std::shared_ptr< const document > m_doc;
   std::string m_file;
};

}  // namespace

py::list to_python( const std::vector< diagnostic >& diagnostics )
{
   py::list out;
   for( const auto& d : diagnostics ) {
      const auto j = nlohmann::json::parse( format_json_object( d ) );
      py_diagnostic p;
      p.file = j.at( "file" ).get< std::string >();
      p.line = j.at( "line" ).get< std::size_t >();
      p.column = j.at( "column" ).get< std::size_t >();
      p.severity = j.at( "severity" ).get< std::string >();
      p.code = j.at( "code" ).get< std::string >();
      p.message = j.at( "message" ).get< std::string >();
      out.append( py::cast( std::move( p ) ) );
   }
   return out;
}

void bind_read( py::module_& m )
{
   py::class_< py_diagnostic >( m, "Diagnostic", R"doc(One finding of the validator (spec/errors.md).

file, line, column (1-based; 0 for the whole file), severity ("error",
"warning" or "note"), code ("E206") and message, exactly as
`benchlog validate --format json` prints them. str(d) is the CLI's first line:

    maze.log:12:1: error: planner 'RRT' declares 5 runs but has 4 [E206]
)doc" )
      .def_readonly( "file", &py_diagnostic::file )
      .def_readonly( "line", &py_diagnostic::line )
      .def_readonly( "column", &py_diagnostic::column )
      .def_readonly( "severity", &py_diagnostic::severity )
      .def_readonly( "code", &py_diagnostic::code )
      .def_readonly( "message", &py_diagnostic::message )
      .def( "to_dict", []( const py_diagnostic& d ) {
         py::dict o;
         o[ "file" ] = d.file;
         o[ "line" ] = d.line;
         o[ "column" ] = d.column;
         o[ "severity" ] = d.severity;
         o[ "code" ] = d.code;
         o[ "message" ] = d.message;
         return o;
      }, "The diagnostic as the dict of `benchlog validate --format json`." )
      .def( "__str__", []( const py_diagnostic& d ) {
         std::string where = d.file;
         if( d.line > 0 ) {
            where += ":" + std::to_string( d.line ) + ":" + std::to_string( d.column );
         }
         return where + ": " + d.severity + ": " + d.message + " [" + d.code + "]";
      } )
      .def( "__repr__", []( const py::object& self ) { return "<benchlog.Diagnostic " + std::string( py::str( self ) ) + ">"; } );

   py::class_< py_report >( m, "Report", R"doc(What validate() found in one log.

valid (no error), dialect (the producer detected, e.g. "ompl", "moveit2"),
diagnostics (list of Diagnostic in file order), errors and warnings (the
diagnostics of that severity, lists: len(report.errors)), and the counts file,
error_count and warning_count (all of them, also those beyond the first 1000
diagnostics, which are dropped: dropped counts them), planners, runs.
)doc" )
      .def_readonly( "file", &py_report::file )
      .def_readonly( "valid", &py_report::valid )
      .def_readonly( "dialect", &py_report::dialect )
      .def_readonly( "diagnostics", &py_report::diagnostics )
      .def_readonly( "errors", &py_report::errors )
      .def_readonly( "warnings", &py_report::warnings )
      .def_readonly( "error_count", &py_report::error_count )
      .def_readonly( "warning_count", &py_report::warning_count )
      .def_readonly( "dropped", &py_report::dropped )
      .def_readonly( "planners", &py_report::planners )
      .def_readonly( "runs", &py_report::runs )
      .def( "__bool__", []( const py_report& r ) { return r.valid; } )
      .def( "__repr__", []( const py_report& r ) {
         return "<benchlog.Report " + r.file + ": " + ( r.valid ? "valid" : "invalid" ) + ", " + r.dialect + ", " + plural( r.planners, "planner" ) + ", " + plural( r.runs, "run" ) + ", " + plural( r.error_count, "error" ) + ", " + plural( r.warning_count, "warning" ) + ">";
      } );

   m.def(
      "_validate",
      []( const py::handle& path, std::optional< std::string > dialect_name, bool strict ) {
         const validate_options options = options_for( dialect_name, strict );
         const source s = source_of( path );
         validation_report report;
         {
            py::gil_scoped_release unlocked;
            report = s.in_memory ? validate_string( s.content, s.path, options ) : validate_file( s.path, options );
         }
         return report_of( report );
      },
      py::arg( "path" ), py::arg( "dialect" ) = py::none(), py::arg( "strict" ) = false,
      "The validation behind benchlog.validate() (path or content as bytes)." );

   py::class_< log_core, std::shared_ptr< log_core > >( m, "_LogCore", "The parsed document behind benchlog.Log." )
      .def_property_readonly( "file", &log_core::file )
      .def( "table", &log_core::table, py::arg( "name" ), "[(column, kind, values, mask)] of a table of spec/csv.md." )
      .def( "to_json", &log_core::to_json, "The JSON document of spec/json.md." )
      .def( "experiment", &log_core::experiment, "The experiment header as a dict." );

   m.def(
      "_read",
      []( const py::handle& path, const std::optional< std::string >& name ) -> py::tuple {
         source s = source_of( path );
         if( s.in_memory && name ) {
            s.path = *name;   // parse(str) names its content <str>
         }
         read_result r;
         {
            py::gil_scoped_release unlocked;
            r = s.in_memory ? read_string( s.content, s.path ) : read_file( s.path );
         }
         const py_report report = report_of( r.report );
         if( !r.report.valid() || !r.parsed ) {
            return py::make_tuple( py::none(), report );
         }
         auto doc = std::make_shared< const document >( std::move( r.doc ) );
         return py::make_tuple( std::make_shared< log_core >( std::move( doc ), s.path ), report );
      },
      py::arg( "path" ), py::arg( "name" ) = py::none(), "(core or None, Report): the parse behind benchlog.read() and benchlog.parse()." );
}

}  // namespace benchlog::python
