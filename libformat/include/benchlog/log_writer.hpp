// The writer API for planner libraries other than OMPL (docs/writer-api.md):
// record an experiment, its planners, runs and progress samples, and write a log
// in the exact layout of ompl::tools::Benchmark, which benchlog validates and
// merges into the same database as OMPL's own logs. Standard C++17 types only.
//
//    benchlog::log_writer log( "maze" );
//    log.set_library( "toyplan", "1.2.0" ).set_time_limit( 1.0 ).set_seed( 42 );
//    auto planner = log.add_planner( "toy_RandomWalk", { { "goal_bias", 0.2 } } );
//    auto run = planner.add_run( { { "time", 0.01 }, { "solved", true } } );
//    run.set_status( benchlog::planner_status::exact_solution );
//    run.add_progress( 0.005, { { "best cost", 12.5 } } );
//    log.write_file( "maze.log" );
//
// Names and values that would make a broken log (a newline, "; " in a value, an
// empty name, '|' in an enum description, a name the database cannot hold) are
// rejected with std::invalid_argument when they are recorded, and write() checks
// the finished text with the validator before it writes a byte.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <iosfwd>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace benchlog {

// The type word a property is declared with.
enum class property_type {
   boolean,       // BOOLEAN: 0 or 1
   integer,       // INTEGER
   real,          // REAL
   enumeration,   // ENUM: an index into the enum of the same name
   text,          // TEXT
};

// "BOOLEAN", "INTEGER", "REAL", "ENUM" or "TEXT".
const char* type_word( property_type type ) noexcept;

// ompl::base::PlannerStatus by index: the values of the "status ENUM" property.
enum class planner_status : unsigned {
   unknown,
   invalid_start,
   invalid_goal,
   unrecognized_goal_type,
   timeout,
   approximate_solution,
   exact_solution,
   crash,
   abort,
   infeasible,
};

// The descriptions of the "status" enum as OMPL's Benchmark writes them (it prints
// "Unknown status" for abort and infeasible too).
const std::vector< std::string >& planner_status_descriptions();

// How REAL values and the numbers of the header are written.
enum class real_format {
   ompl,       // 6 significant digits in the C locale, as OMPL 1.4.2 and later write them
   shortest,   // the shortest text that reads back to the same double
};

// A typed value. Implicit conversions give the type: bool is BOOLEAN, integers
// are INTEGER, floating point is REAL, strings are TEXT, planner_status is ENUM.
class property_value {
public:
   property_value( bool value ) : m_type( property_type::boolean ), m_text( value ? "1" : "0" ) {}

   template< typename Integer, std::enable_if_t< std::is_integral_v< Integer > && !std::is_same_v< Integer, bool > && !std::is_same_v< Integer, char >, int > = 0 >
   property_value( Integer value ) : m_type( property_type::integer ), m_text( std::to_string( value ) )
   {}

   property_value( double value ) noexcept : m_type( property_type::real ), m_real( value ) {}
   property_value( float value ) noexcept : m_type( property_type::real ), m_real( value ) {}
   property_value( const char* value ) : m_type( property_type::text ), m_text( value == nullptr ? "" : value ) {}
   property_value( std::string value ) : m_type( property_type::text ), m_text( std::move( value ) ) {}
   property_value( planner_status status ) : m_type( property_type::enumeration ), m_text( std::to_string( static_cast< unsigned >( status ) ) ) {}

   // An ENUM value given by its index.
   static property_value enum_index( std::size_t index );

   property_type type() const noexcept { return m_type; }
   double real() const noexcept { return m_real; }             // for REAL values
   const std::string& text() const noexcept { return m_text; } // for all other types

private:
   property_type m_type;
   double m_real = 0.0;
   std::string m_text;
};

// "name" (the type follows from the value) or "name TYPE" (the type is given, as
// in OMPL's own run properties "time REAL"; then a TEXT value is read as that type).
using property_list = std::initializer_list< std::pair< std::string, property_value > >;
using property_vector = std::vector< std::pair< std::string, property_value > >;

namespace detail {
struct writer_data;
struct planner_data;
}  // namespace detail

// One run of a planner. A handle: copy it freely; it stays valid as long as the
// log_writer that made it.
class run_recorder {
public:
   // Sets a run property; a property a run does not set is written as an empty cell.
   run_recorder& set( const std::string& name, const property_value& value );
   run_recorder& set( property_list properties );
   run_recorder& set( const property_vector& properties );
   // "status ENUM", with OMPL's descriptions.
   run_recorder& set_status( planner_status status );

   // A progress sample at `time` seconds after the start of the run ("time REAL").
   // Samples of a run must come in increasing time; values are numbers.
   run_recorder& add_progress( double time, property_list values = {} );
   run_recorder& add_progress( double time, const property_vector& values );

   std::size_t index() const noexcept { return m_index; }

private:
   friend class planner_recorder;
   run_recorder( detail::planner_data* planner, std::size_t index ) noexcept : m_planner( planner ), m_index( index ) {}

   detail::planner_data* m_planner;
   std::size_t m_index;
};

// One planner (configuration). A handle, like run_recorder.
class planner_recorder {
public:
   // A planner parameter, written "name = value" among the common properties.
   planner_recorder& set_parameter( const std::string& name, const property_value& value );
   // Declares a progress property so that the planner gets a progress section even
   // if no run records a sample, as OMPL does for planners that report progress.
   // The key form is OMPL's own: "best cost REAL".
   planner_recorder& declare_progress_property( const std::string& name, property_type type );
   planner_recorder& declare_progress_property( const std::string& name_and_type );

   run_recorder add_run();
   run_recorder add_run( property_list properties );
   run_recorder add_run( const property_vector& properties );
   run_recorder run( std::size_t index ) const;   // std::out_of_range if there is no such run

   const std::string& name() const noexcept;
   std::size_t run_count() const noexcept;

private:
   friend class log_writer;
   explicit planner_recorder( detail::planner_data* planner ) noexcept : m_planner( planner ) {}

   detail::planner_data* m_planner;
};

// One experiment: the header of the log and its planners.
class log_writer {
public:
   // The name is written on the "Experiment" line; it must not be empty.
   explicit log_writer( std::string experiment_name );
   ~log_writer();
   log_writer( log_writer&& ) noexcept;
   log_writer& operator=( log_writer&& ) noexcept;
   log_writer( const log_writer& ) = delete;
   log_writer& operator=( const log_writer& ) = delete;

   // "<library> version <version>" (default "UNKNOWN version 0.0.0"); Planner Arena
   // tells versions apart by it. Neither may contain whitespace; the version may be empty.
   log_writer& set_library( std::string name, std::string version );
   // Default: the host name of this machine.
   log_writer& set_host( std::string host );
   // Default: the time the log_writer was made, local time "YYYY-MM-DD HH:MM:SS".
   log_writer& set_start_time( std::chrono::system_clock::time_point start );
   log_writer& set_date( std::string date );
   // An experiment property "name TYPE = value", e.g. ( "map size", 32 ).
   log_writer& set_property( const std::string& name, const property_value& value );
   // The texts of the setup and cpuinfo blocks (a final newline is added if missing).
   log_writer& set_setup( std::string text );
   log_writer& set_cpuinfo( std::string text );
   log_writer& set_seed( std::uint64_t seed );
   log_writer& set_time_limit( double seconds );
   log_writer& set_memory_limit( double megabytes );
   // Default: the largest number of runs of any planner.
   log_writer& set_run_count( std::uint64_t runs );
   // Default: the seconds from making the log_writer to writing it.
   log_writer& set_total_time( double seconds );
   // An enum for ENUM properties of the same name. "status" is declared already
   // with OMPL's descriptions; declaring it again replaces them.
   log_writer& set_enum( const std::string& name, std::vector< std::string > descriptions );
   log_writer& set_real_format( real_format format );

   planner_recorder add_planner( std::string name, property_list parameters = {} );
   planner_recorder add_planner( std::string name, const property_vector& parameters );
   std::size_t planner_count() const noexcept;

   // The log text. Throws std::invalid_argument if the log would not be valid
   // (e.g. an ENUM value outside its enum), with the reason.
   std::string to_string() const;
   void write( std::ostream& out ) const;   // std::runtime_error if the stream fails
   // Writes a temporary file beside `path` and renames it, so `path` is never
   // half-written. std::runtime_error on I/O failure.
   void write_file( const std::string& path ) const;

private:
   std::unique_ptr< detail::writer_data > m;
};

}  // namespace benchlog
