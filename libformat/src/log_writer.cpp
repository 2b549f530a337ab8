// The writer API: records what an outside planner library measured and formats
// it in OMPL's layout (Benchmark::saveResultsToStream), then checks the text with
// the validator before anyone sees it.
#include "benchlog/log_writer.hpp"

#include "log_writer_data.hpp"
#include "benchlog/validator.hpp"

namespace benchlog {

using namespace detail::writing;


const char* type_word( property_type type ) noexcept
{
   return canonical_word( type );
}

const std::vector< std::string >& planner_status_descriptions()
{
   static const std::vector< std::string > descriptions = {
      "Unknown status", "Invalid start", "Invalid goal", "Unrecognized goal type", "Timeout", "Approximate solution", "Exact solution", "Crash", "Unknown status", "Unknown status",
   };
   return descriptions;
}

property_value property_value::enum_index( std::size_t index )
{
   property_value v( planner_status::unknown );
   v.m_text = std::to_string( index );
   return v;
}

// run_recorder

run_recorder& run_recorder::set( const std::string& name, const property_value& value )
{
   auto [ declared, c ] = admit( m_planner->run_properties, name, value, &m_planner->name );
   store( m_planner->runs.at( m_index ).values, *declared, std::move( c ) );
   return *this;
}

run_recorder& run_recorder::set( property_list properties )
{
   for( const auto& [ name, value ] : properties ) {
      set( name, value );
   }
   return *this;
}

run_recorder& run_recorder::set( const property_vector& properties )
{
   for( const auto& [ name, value ] : properties ) {
      set( name, value );
   }
   return *this;
}

run_recorder& run_recorder::set_status( planner_status status )
{
   return set( "status", status );
}

run_recorder& run_recorder::add_progress( double time, property_list values )
{
   return add_progress( time, property_vector( values.begin(), values.end() ) );
}

run_recorder& run_recorder::add_progress( double time, const property_vector& values )
{
   if( !std::isfinite( time ) ) {
      reject( "a progress sample of " + owner_text( &m_planner->name ) + " has a time that is not finite" );
   }
   auto& run = m_planner->runs.at( m_index );
   if( !run.progress.empty() && !( time > run.progress.back().time ) ) {
      reject( "progress samples of a run of " + owner_text( &m_planner->name ) + " must come in increasing time" );
   }
   detail::progress_sample sample;
   sample.time = time;
   for( const auto& [ key, value ] : values ) {
      auto [ declared, c ] = admit( m_planner->progress_properties, key, value, &m_planner->name );
      store( sample.values, *declared, std::move( c ) );
   }
   run.progress.push_back( std::move( sample ) );
   return *this;
}

// planner_recorder

planner_recorder& planner_recorder::set_parameter( const std::string& name, const property_value& value )
{
   check_line( name, "a parameter name" );
   if( name.find( " = " ) != std::string::npos ) {
      reject( "parameter name '" + name + "' contains \" = \"" );
   }
   if( has_control( value.text() ) ) {
      reject( "the value of parameter '" + name + "' contains a newline or another control character" );
   }
   cell c = value.type() == property_type::real ? number_cell( value.real() ) : cell{ cell::state::text, 0.0, value.text() };
   m_planner->parameters[ name ] = std::move( c );
   return *this;
}

planner_recorder& planner_recorder::declare_progress_property( const std::string& name, property_type type )
{
   return declare_progress_property( name + ' ' + type_word( type ) );
}

planner_recorder& planner_recorder::declare_progress_property( const std::string& name_and_type )
{
   const auto [ name, word ] = split_key( name_and_type );
   if( word.empty() ) {
      reject( "progress property '" + name_and_type + "' needs its type, as in 'best cost REAL'" );
   }
   const property_value zero = kind_of_type( word ) == value_kind::real ? property_value( 0.0 ) : property_value( 0 );
   admit( m_planner->progress_properties, name_and_type, zero, &m_planner->name );
   return *this;
}

run_recorder planner_recorder::add_run()
{
   m_planner->runs.emplace_back();
   return run_recorder( m_planner, m_planner->runs.size() - 1 );
}

run_recorder planner_recorder::add_run( property_list properties )
{
   return add_run( property_vector( properties.begin(), properties.end() ) );
}

run_recorder planner_recorder::add_run( const property_vector& properties )
{
   run_recorder run = add_run();
   try {
      run.set( properties );
   }
   catch( ... ) {
      m_planner->runs.pop_back();   // no half-recorded run
      throw;
   }
   return run;
}

run_recorder planner_recorder::run( std::size_t index ) const
{
   if( index >= m_planner->runs.size() ) {
      throw std::out_of_range( "benchlog::log_writer: planner '" + m_planner->name + "' has no run " + std::to_string( index ) );
   }
   return run_recorder( m_planner, index );
}

const std::string& planner_recorder::name() const noexcept
{
   return m_planner->name;
}

std::size_t planner_recorder::run_count() const noexcept
{
   return m_planner->runs.size();
}

// log_writer

log_writer::log_writer( std::string experiment_name ) : m( std::make_unique< detail::writer_data >() )
{
   check_line( experiment_name, "the experiment name" );
   m->experiment = std::move( experiment_name );
   m->experiment_properties.of = property_set::table::experiments;
   m->host = host_name();
   m->date = local_date( std::chrono::system_clock::now() );
   m->enums.emplace_back( "status", planner_status_descriptions() );
}

log_writer::~log_writer() = default;
log_writer::log_writer( log_writer&& ) noexcept = default;
log_writer& log_writer::operator=( log_writer&& ) noexcept = default;

log_writer& log_writer::set_library( std::string name, std::string version )
{
   if( name.empty() || has_space( name ) ) {
      reject( "library name '" + name + "' must be one word: the reference reader takes the first word of the version line" );
   }
   if( has_space( version ) ) {
      reject( "version '" + version + "' must not contain whitespace: the reference reader keeps only its last word" );
   }
   m->library = std::move( name );
   m->version = std::move( version );
   return *this;
}

log_writer& log_writer::set_host( std::string host )
{
   if( host.empty() || has_space( host ) ) {
      reject( "host name '" + host + "' must be one word: the reference reader keeps only the last word" );
   }
   m->host = std::move( host );
   return *this;
}

log_writer& log_writer::set_start_time( std::chrono::system_clock::time_point start )
{
   m->date = local_date( start );
   return *this;
}

log_writer& log_writer::set_date( std::string date )
{
   check_line( date, "the date" );
   m->date = std::move( date );
   return *this;
}

log_writer& log_writer::set_property( const std::string& name, const property_value& value )
{
   // Checked before the property is declared: a rejected call leaves no trace.
   if( value.type() != property_type::real && value.text().empty() ) {
      reject( "experiment property '" + name + "' has an empty value" );
   }
   if( value.text().find( " = " ) != std::string::npos ) {
      reject( "the value of experiment property '" + name + "' contains \" = \", which the reference reader splits on" );
   }
   auto [ declared, c ] = admit( m->experiment_properties, name, value, nullptr );
   store( m->experiment_values, *declared, std::move( c ) );
   return *this;
}

log_writer& log_writer::set_setup( std::string text )
{
   check_block( text, "setup" );
   m->setup = block_text( std::move( text ) );
   return *this;
}

log_writer& log_writer::set_cpuinfo( std::string text )
{
   check_block( text, "cpuinfo" );
   m->cpuinfo = block_text( std::move( text ) );
   return *this;
}

log_writer& log_writer::set_seed( std::uint64_t seed )
{
   m->seed = seed;
   return *this;
}

log_writer& log_writer::set_time_limit( double seconds )
{
   check_finite( seconds, "the time limit" );
   m->time_limit = seconds;
   return *this;
}

log_writer& log_writer::set_memory_limit( double megabytes )
{
   check_finite( megabytes, "the memory limit" );
   m->memory_limit = megabytes;
   return *this;
}

log_writer& log_writer::set_run_count( std::uint64_t runs )
{
   m->run_count = runs;
   return *this;
}

log_writer& log_writer::set_total_time( double seconds )
{
   check_finite( seconds, "the total time" );
   m->total_time = seconds;
   return *this;
}

log_writer& log_writer::set_enum( const std::string& name, std::vector< std::string > descriptions )
{
   check_property_name( name, property_set::table::runs );
   if( descriptions.empty() ) {
      reject( "enum '" + name + "' has no descriptions" );
   }
   std::string line = name;
   for( const auto& d : descriptions ) {
      check_line( d, "an enum description" );
      if( d.find( '|' ) != std::string::npos ) {
         reject( "enum description '" + d + "' of '" + name + "' contains '|', the separator of enum values" );
      }
      line += '|' + d;
   }
   // "<token> planners" would be read as the planner count.
   constexpr std::string_view planners = " planners";
   if( line.size() > planners.size() && line.compare( line.size() - planners.size(), planners.size(), planners ) == 0 && line.find( ' ' ) == line.size() - planners.size() ) {
      reject( "enum '" + name + "' would be read as the '<n> planners' line" );
   }
   for( auto& e : m->enums ) {
      if( e.first == name ) {
         e.second = std::move( descriptions );
         return *this;
      }
   }
   m->enums.emplace_back( name, std::move( descriptions ) );
   return *this;
}

log_writer& log_writer::set_real_format( real_format format )
{
   m->reals = format;
   return *this;
}

planner_recorder log_writer::add_planner( std::string name, property_list parameters )
{
   return add_planner( std::move( name ), property_vector( parameters.begin(), parameters.end() ) );
}

planner_recorder log_writer::add_planner( std::string name, const property_vector& parameters )
{
   check_line( name, "the planner name" );
   if( name == "." ) {
      reject( "the planner name '.' would end the planner block" );
   }
   check_new_planner_name( name, m->planners );
   auto data = std::make_unique< detail::planner_data >();
   data->name = std::move( name );
   data->run_properties.of = property_set::table::runs;
   data->progress_properties.of = property_set::table::progress;
   planner_recorder planner( data.get() );
   for( const auto& [ key, value ] : parameters ) {
      planner.set_parameter( key, value );
   }
   m->planners.push_back( std::move( data ) );
   return planner;
}

std::size_t log_writer::planner_count() const noexcept
{
   return m->planners.size();
}

}  // namespace benchlog
