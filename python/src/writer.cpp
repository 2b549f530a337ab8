// benchlog.LogWriter over benchlog::log_writer (benchlog/log_writer.hpp).
#include <pybind11/stl.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "benchlog/log_writer.hpp"
#include "bindings.hpp"

namespace benchlog::python {

namespace {

// An ENUM value given by its index (property_value::enum_index).
struct enum_index {
   std::size_t index;
};

// The writer's messages start with "benchlog::log_writer: "; Python names the class itself.
template< typename F >
auto checked( F&& f ) -> decltype( f() )
{
   try {
      return f();
   }
   catch( const std::invalid_argument& e ) {
      std::string message = e.what();
      const std::string prefix = "benchlog::log_writer: ";
      if( message.compare( 0, prefix.size(), prefix ) == 0 ) {
         message.erase( 0, prefix.size() );
      }
      throw py::value_error( message );
   }
}

std::string utf8( const py::handle& s )
{
   PyObject* b = PyUnicode_AsEncodedString( s.ptr(), "utf-8", "surrogateescape" );
   if( b == nullptr ) {
      throw py::error_already_set();
   }
   return std::string( py::reinterpret_steal< py::bytes >( b ) );
}

std::string name_of( const py::handle& key )
{
   if( !PyUnicode_Check( key.ptr() ) ) {
      throw py::type_error( "property names are str, not " + std::string( py::str( key.get_type().attr( "__name__" ) ) ) );
   }
   return utf8( key );
}

// bool -> BOOLEAN, int -> INTEGER, float -> REAL, str -> TEXT, PlannerStatus and
// EnumIndex -> ENUM; NumPy scalars as their Python values.
property_value value_of( const std::string& name, const py::handle& v )
{
   if( PyBool_Check( v.ptr() ) ) {
      return property_value( v.ptr() == Py_True );
   }
   if( py::isinstance< planner_status >( v ) ) {
      return property_value( v.cast< planner_status >() );
   }
   if( py::isinstance< enum_index >( v ) ) {
      return property_value::enum_index( v.cast< enum_index >().index );
   }
   if( PyLong_Check( v.ptr() ) ) {
      int overflow = 0;
      const long long i = PyLong_AsLongLongAndOverflow( v.ptr(), &overflow );
      if( overflow != 0 ) {
         throw py::value_error( "the value of '" + name + "' does not fit in 64 bits" );
      }
      return property_value( i );
   }
   if( PyFloat_Check( v.ptr() ) ) {
      return property_value( PyFloat_AsDouble( v.ptr() ) );
   }
   if( PyUnicode_Check( v.ptr() ) ) {
      return property_value( utf8( v ) );
   }
   if( py::hasattr( v, "dtype" ) && py::hasattr( v, "item" ) ) {   // numpy.float64(1.5), numpy.bool_(True), ...
      const py::object item = v.attr( "item" )();
      if( !py::hasattr( item, "dtype" ) ) {
         return value_of( name, item );
      }
   }
   throw py::type_error( "the value of '" + name + "' is a " + std::string( py::str( v.get_type().attr( "__name__" ) ) ) + "; use bool, int, float, str or benchlog.PlannerStatus" );
}

property_vector properties_of( const py::handle& properties )
{
   property_vector out;
   if( properties.is_none() ) {
      return out;
   }
   if( !PyDict_Check( properties.ptr() ) ) {
      throw py::type_error( "properties are a dict of name to value" );
   }
   for( const auto& [ key, value ] : py::reinterpret_borrow< py::dict >( properties ) ) {
      std::string name = name_of( key );
      property_value v = value_of( name, value );
      out.emplace_back( std::move( name ), std::move( v ) );
   }
   return out;
}

// Handles keep the writer alive: a Planner or Run outliving its LogWriter object stays valid.
struct py_writer {
   std::shared_ptr< log_writer > w;
   std::string name;
   py::object path = py::none();              // LogWriter(name, path): written when a `with` block ends
   std::vector< planner_recorder > planners;   // for repr's run count
};

std::string writer_repr( const py_writer& w )
{
   std::size_t runs = 0;
   for( const auto& p : w.planners ) {
      runs += p.run_count();
   }
   std::string out = "<benchlog.LogWriter " + std::string( py::repr( py::str( w.name ) ) );
   if( !w.path.is_none() ) {
      out += " -> " + std::string( py::str( w.path ) );
   }
   return out + ": " + plural( w.planners.size(), "planner" ) + ", " + plural( runs, "run" ) + ">";
}

// The log through write_file_atomically: an I/O failure is an OSError with errno and filename.
void write_log( const py_writer& w, const py::handle& path )
{
   const std::string p = path_argument( path );
   const std::string log = checked( [ & ] { return w.w->to_string(); } );
   py::gil_scoped_release unlocked;
   write_file_atomically( p, log );
}
struct py_planner {
   std::shared_ptr< log_writer > w;
   planner_recorder p;
};
struct py_run {
   std::shared_ptr< log_writer > w;
   run_recorder r;
};

}  // namespace

void bind_writer( py::module_& m )
{
   py::enum_< planner_status >( m, "PlannerStatus", "ompl::base::PlannerStatus: the values of the 'status ENUM' run property." )
      .value( "UNKNOWN", planner_status::unknown )
      .value( "INVALID_START", planner_status::invalid_start )
      .value( "INVALID_GOAL", planner_status::invalid_goal )
      .value( "UNRECOGNIZED_GOAL_TYPE", planner_status::unrecognized_goal_type )
      .value( "TIMEOUT", planner_status::timeout )
      .value( "APPROXIMATE_SOLUTION", planner_status::approximate_solution )
      .value( "EXACT_SOLUTION", planner_status::exact_solution )
      .value( "CRASH", planner_status::crash )
      .value( "ABORT", planner_status::abort )
      .value( "INFEASIBLE", planner_status::infeasible );

   py::enum_< property_type >( m, "PropertyType", "The type word a property is declared with." )
      .value( "BOOLEAN", property_type::boolean )
      .value( "INTEGER", property_type::integer )
      .value( "REAL", property_type::real )
      .value( "ENUM", property_type::enumeration )
      .value( "TEXT", property_type::text );

   py::enum_< real_format >( m, "RealFormat", "How REAL values are written: OMPL (6 significant digits, as OMPL) or SHORTEST (reads back exactly)." )
      .value( "OMPL", real_format::ompl )
      .value( "SHORTEST", real_format::shortest );

   py::class_< enum_index >( m, "EnumIndex", "An ENUM value given by its index into the enum of the same name (LogWriter.set_enum)." )
      .def( py::init< std::size_t >(), py::arg( "index" ) )
      .def_readonly( "index", &enum_index::index )
      .def( "__repr__", []( const enum_index& e ) { return "benchlog.EnumIndex(" + std::to_string( e.index ) + ")"; } );

   py::class_< py_run >( m, "Run", "One run of a planner (Planner.add_run). Methods return the run, for chaining." )
      .def_property_readonly( "index", []( const py_run& r ) { return r.r.index(); }, "0-based index of the run within its planner." )
      .def(
         "set",
         []( py_run& r, const py::handle& name_or_properties, const py::handle& value ) -> py_run& {
            if( PyDict_Check( name_or_properties.ptr() ) ) {
               const property_vector properties = properties_of( name_or_properties );
               checked( [ & ] { return &r.r.set( properties ); } );
               return r;
            }
            const std::string name = name_of( name_or_properties );
            const property_value v = value_of( name, value );
            checked( [ & ] { return &r.r.set( name, v ); } );
            return r;
         },
         py::arg( "name_or_properties" ), py::arg( "value" ) = py::none(), py::return_value_policy::reference_internal,
         R"doc(Set run properties: run.set("time", 0.25) or run.set({"time": 0.25, "solved": True}).

A property a run does not set is an empty cell. ValueError, naming the property,
for a name or value that would break the log, or a value of another type than
the property has in this planner.)doc" )
      .def(
         "set_status", []( py_run& r, planner_status s ) -> py_run& { checked( [ & ] { return &r.r.set_status( s ); } ); return r; }, py::arg( "status" ),
         py::return_value_policy::reference_internal, "The 'status ENUM' property, with OMPL's descriptions: run.set_status(benchlog.PlannerStatus.EXACT_SOLUTION)." )
      .def(
         "add_progress",
         []( py_run& r, double time, const py::handle& values ) -> py_run& {
            const property_vector v = properties_of( values );
            checked( [ & ] { return &r.r.add_progress( time, v ); } );
            return r;
         },
         py::arg( "time" ), py::arg( "values" ) = py::none(), py::return_value_policy::reference_internal,
         "A progress sample `time` seconds into the run: run.add_progress(0.1, {\"best cost\": 12.5}). Times increase; values are numbers." );

   py::class_< py_planner >( m, "Planner", "One planner (configuration) of a LogWriter. Methods return the planner, for chaining." )
      .def_property_readonly( "name", []( const py_planner& p ) { return p.p.name(); } )
      .def_property_readonly( "run_count", []( const py_planner& p ) { return p.p.run_count(); } )
      .def(
         "set_parameter",
         []( py_planner& p, const py::handle& name, const py::handle& value ) -> py_planner& {
            const std::string n = name_of( name );
            const property_value v = value_of( n, value );
            checked( [ & ] { return &p.p.set_parameter( n, v ); } );
            return p;
         },
         py::arg( "name" ), py::arg( "value" ), py::return_value_policy::reference_internal, "A planner parameter, written 'name = value' among the common properties." )
      .def(
         "declare_progress_property",
         []( py_planner& p, const std::string& name, std::optional< property_type > type ) -> py_planner& {
            checked( [ & ] { return type ? &p.p.declare_progress_property( name, *type ) : &p.p.declare_progress_property( name ); } );
            return p;
         },
         py::arg( "name" ), py::arg( "type" ) = py::none(), py::return_value_policy::reference_internal,
         "Declare a progress property (\"best cost\", PropertyType.REAL) or (\"best cost REAL\"): the planner gets a progress section even if no run records a sample." )
      .def(
         "add_run",
         []( py_planner& p, const py::handle& properties ) {
            const property_vector v = properties_of( properties );
            return py_run{ p.w, checked( [ & ] { return p.p.add_run( v ); } ) };
         },
         py::arg( "properties" ) = py::none(), "A new run with these properties: planner.add_run({\"time\": 0.3, \"solved\": True}) -> Run." )
      .def(
         "run", []( const py_planner& p, std::size_t index ) { return py_run{ p.w, p.p.run( index ) }; }, py::arg( "index" ), "The run of that index (IndexError if there is none)." );

   py::class_< py_writer >( m, "LogWriter", R"doc(Write an OMPL benchmark log from any planner library (docs/writer-api.md).

    log = benchlog.LogWriter("maze")
    log.set_library("mylib", "1.0").set_time_limit(1.0).set_seed(42)
    planner = log.add_planner("my_RRT", {"range": 0.1})
    run = planner.add_run({"time": 0.01, "solved": True})
    run.set_status(benchlog.PlannerStatus.EXACT_SOLUTION)
    run.add_progress(0.005, {"best cost": 12.5})
    log.write("maze.log")

Python bool, int, float and str become BOOLEAN, INTEGER, REAL and TEXT
properties. What would break a log raises ValueError naming the property when it
is recorded; write() and to_string() validate the finished log before any byte
is written. The layout is exactly ompl::tools::Benchmark's.

As a context manager, with the file given: the log is written when the block
ends without an exception, and not at all (no file, an old one untouched) when
it raises:

    with benchlog.LogWriter("maze", "maze.log") as log:
        log.add_planner("my_RRT").add_run({"time": 0.01})
)doc" )
      .def( py::init( []( const std::string& name, const py::object& path ) {
         if( !path.is_none() ) {
            path_argument( path );   // TypeError now rather than at the end of the block
         }
         return py_writer{ checked( [ & ] { return std::make_shared< log_writer >( name ); } ), name, path, {} };
      } ), py::arg( "experiment_name" ), py::arg( "path" ) = py::none() )
      .def_property_readonly( "path", []( const py_writer& w ) { return w.path; }, "The file a `with` block writes when it ends (None: none given)." )
      .def( "__repr__", &writer_repr )
      .def(
         "__enter__",
         []( py_writer& w ) -> py_writer& {
            if( w.path.is_none() ) {
               throw py::value_error( "with LogWriter(...) needs the file to write: LogWriter(experiment_name, path)" );
            }
            return w;
         },
         py::return_value_policy::reference_internal )
      .def(
         "__exit__",
         []( const py_writer& w, const py::handle& type, const py::handle&, const py::handle& ) {
            if( type.is_none() ) {
               write_log( w, w.path );   // the block succeeded: the whole log, validated, or an exception
            }
            return false;   // an exception in the block propagates; nothing is written
         } )
#define BENCHLOG_SETTER( NAME, TYPE, DOC ) \
   def( \
      #NAME, []( py_writer& w, TYPE v ) -> py_writer& { checked( [ & ] { return &w.w->NAME( v ); } ); return w; }, py::arg( "value" ), \
      py::return_value_policy::reference_internal, DOC )
      .BENCHLOG_SETTER( set_host, std::string, "The 'Running on' host (default: this machine's name)." )
      .BENCHLOG_SETTER( set_date, std::string, "The 'Starting at' date, 'YYYY-MM-DD HH:MM:SS' (default: when the writer was made)." )
      .BENCHLOG_SETTER( set_setup, std::string, "The text of the setup block." )
      .BENCHLOG_SETTER( set_cpuinfo, std::string, "The text of the cpuinfo block." )
      .BENCHLOG_SETTER( set_seed, std::uint64_t, "The random seed line." )
      .BENCHLOG_SETTER( set_time_limit, double, "Seconds per run." )
      .BENCHLOG_SETTER( set_memory_limit, double, "MB per run." )
      .BENCHLOG_SETTER( set_run_count, std::uint64_t, "Runs per planner (default: the most runs of any planner)." )
      .BENCHLOG_SETTER( set_total_time, double, "Seconds spent to collect the data (default: since the writer was made)." )
      .BENCHLOG_SETTER( set_real_format, real_format, "RealFormat.OMPL (default) or RealFormat.SHORTEST." )
#undef BENCHLOG_SETTER
      .def(
         "set_library", []( py_writer& w, const std::string& name, const std::string& version ) -> py_writer& { checked( [ & ] { return &w.w->set_library( name, version ); } ); return w; },
         py::arg( "name" ), py::arg( "version" ), py::return_value_policy::reference_internal, "The version line '<name> version <version>' (default 'UNKNOWN version 0.0.0')." )
      .def(
         "set_property",
         []( py_writer& w, const py::handle& name, const py::handle& value ) -> py_writer& {
            const std::string n = name_of( name );
            const property_value v = value_of( n, value );
            checked( [ & ] { return &w.w->set_property( n, v ); } );
            return w;
         },
         py::arg( "name" ), py::arg( "value" ), py::return_value_policy::reference_internal, "An experiment property 'name TYPE = value': log.set_property(\"map size\", 32)." )
      .def(
         "set_enum", []( py_writer& w, const std::string& name, std::vector< std::string > descriptions ) -> py_writer& { checked( [ & ] { return &w.w->set_enum( name, std::move( descriptions ) ); } ); return w; },
         py::arg( "name" ), py::arg( "descriptions" ), py::return_value_policy::reference_internal, "An enum for ENUM properties of that name ('status' is declared already)." )
      .def(
         "add_planner",
         []( py_writer& w, const std::string& name, const py::handle& parameters ) {
            const property_vector v = properties_of( parameters );
            py_planner p{ w.w, checked( [ & ] { return w.w->add_planner( name, v ); } ) };
            w.planners.push_back( p.p );
            return p;
         },
         py::arg( "name" ), py::arg( "parameters" ) = py::none(), "A planner block with these parameters: log.add_planner(\"my_RRT\", {\"range\": 0.1}) -> Planner." )
      .def_property_readonly( "planner_count", []( const py_writer& w ) { return w.w->planner_count(); } )
      .def(
         "to_string", []( const py_writer& w ) { return text( checked( [ & ] { return w.w->to_string(); } ) ); },
         "The log text; ValueError (with the reason) if the log would not be valid." )
      .def(
         "write", &write_log, py::arg( "path" ),
         "Write the log to `path` through a temporary file and a rename (never half-written); ValueError if it would not be valid, "
         "OSError (FileNotFoundError, PermissionError, IsADirectoryError, ...; errno and filename set) if it cannot be written." );
}

}  // namespace benchlog::python
