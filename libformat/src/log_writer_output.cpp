// The writer API's output: the recorded experiment as a log in OMPL's layout
// (log_writer::to_string), checked by the validator, and written to a stream or
// a file.
#include "benchlog/log_writer.hpp"
#include "benchlog/atomic_file.hpp"

#include "log_writer_data.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <map>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <tuple>
#include "benchlog/validator.hpp"
#include "benchlog/value.hpp"
#include "sql_words.hpp"

namespace benchlog {

using namespace detail::writing;

std::string log_writer::to_string() const
{
   const real_format f = m->reals;
   const double seconds_since_start = std::chrono::duration< double >( std::chrono::steady_clock::now() - m->created ).count();

   // What needs the whole experiment: every ENUM value inside its enum.
   std::map< std::string, std::size_t > enum_sizes;
   for( const auto& [ name, descriptions ] : m->enums ) {
      enum_sizes[ name ] = descriptions.size();
   }
   for( const auto& p : m->planners ) {
      for( const auto& [ name, d ] : p->run_properties.types ) {
         if( d.kind != value_kind::enum_index ) {
            continue;
         }
         const auto size = enum_sizes.find( name );
         if( size == enum_sizes.end() ) {
            reject( "ENUM property '" + name + "' of planner '" + p->name + "' has no enum: declare it with set_enum( \"" + name + "\", { ... } )" );
         }
         for( const auto& r : p->runs ) {
            const cell* c = cell_at( r.values, d );
            if( c != nullptr && ( c->text.size() > 9 || std::stoul( c->text ) >= size->second ) ) {
               reject( "value " + c->text + " of ENUM property '" + name + "' of planner '" + p->name + "' is outside its enum of " + std::to_string( size->second ) + " values" );
            }
         }
      }
   }

   std::string out;
   out += m->library;
   out += " version ";   // "OMPL version " when the version is empty, as OMPL 1.5 writes it
   out += m->version;
   out += "\nExperiment ";
   out += m->experiment;
   out += '\n';
   const auto experiment_properties = sorted( m->experiment_properties );
   append_count( out, experiment_properties.size(), "experiment properties" );
   for( const auto& [ key, d ] : experiment_properties ) {
      out += key;
      out += " = ";
      append_cell( out, m->experiment_values.at( d->column ), f );
      out += '\n';
   }
   out += "Running on ";
   out += m->host;
   out += "\nStarting at ";
   out += m->date;
   out += "\n<<<|\n";
   out += m->setup;
   out += "|>>>\n<<<|\n";
   out += m->cpuinfo;
   out += "|>>>\n";
   out += std::to_string( m->seed );
   out += " is the random seed\n";
   append_real( out, m->time_limit, f );
   out += " seconds per run\n";
   append_real( out, m->memory_limit, f );
   out += " MB per run\n";
   std::size_t most_runs = 0;
   for( const auto& p : m->planners ) {
      most_runs = std::max( most_runs, p->runs.size() );
   }
   out += std::to_string( m->run_count ? *m->run_count : most_runs );
   out += " runs per planner\n";
   append_real( out, m->total_time ? *m->total_time : seconds_since_start, f );
   out += " seconds spent to collect the data\n";
   append_count( out, m->enums.size(), m->enums.size() == 1 ? "enum type" : "enum types" );
   for( const auto& [ name, descriptions ] : m->enums ) {
      out += name;
      for( const auto& d : descriptions ) {
         out += '|';
         out += d;
      }
      out += '\n';
   }
   append_count( out, m->planners.size(), "planners" );

   for( const auto& p : m->planners ) {
      out += p->name;
      out += '\n';
      append_count( out, p->parameters.size(), "common properties" );
      for( const auto& [ name, value ] : p->parameters ) {
         out += name;
         out += " = ";
         append_cell( out, value, f );
         out += '\n';
      }
      const auto properties = sorted( p->run_properties );
      append_count( out, properties.size(), "properties for each run" );
      for( const auto& key : properties ) {
         out += key.first;
         out += '\n';
      }
      append_count( out, p->runs.size(), "runs" );
      for( const auto& r : p->runs ) {
         for( const auto& key : properties ) {
            if( const cell* c = cell_at( r.values, *key.second ) ) {
               append_cell( out, *c, f );
            }
            out += "; ";
         }
         out += '\n';
      }

      const bool any_sample = std::any_of( p->runs.begin(), p->runs.end(), []( const detail::run_data& r ) { return !r.progress.empty(); } );
      if( any_sample || !p->progress_properties.types.empty() ) {
         property_set progress = p->progress_properties;
         const declaration* time = &progress.types.emplace( "time", declaration{ "REAL", value_kind::real, false, progress.types.size() } ).first->second;
         const auto names = sorted( progress );
         append_count( out, names.size(), "progress properties for each run" );
         for( const auto& key : names ) {
            out += key.first;
            out += '\n';
         }
         append_count( out, p->runs.size(), "runs" );
         for( const auto& r : p->runs ) {
            std::string previous_time;
            for( const auto& sample : r.progress ) {
               // Two times that format alike would be one database key: keep them apart.
               std::string t = format_real( sample.time, f );
               if( t == previous_time ) {
                  t = format_real( sample.time, real_format::shortest );
               }
               for( const auto& key : names ) {
                  if( key.second == time ) {
                     out += t;
                  }
                  else if( const cell* c = cell_at( sample.values, *key.second ) ) {
                     append_cell( out, *c, f );
                  }
                  out += ',';
               }
               out += ';';
               previous_time = std::move( t );
            }
            out += '\n';
         }
      }
      out += ".\n";
   }

   // The last line of defence: what the validator rejects, or what would not
   // merge, is never written.
   const validation_report report = validate_string( out, "<log_writer>" );
   for( const auto& d : report.diagnostics ) {
      if( d.is_error() || info( d.id ).breaks == impact::merge ) {
         reject( "the log would be rejected: line " + std::to_string( d.pos.line ) + ": " + d.message + " [" + std::string( code_text( d.id ) ) + "]" );
      }
   }
   return out;
}

void log_writer::write( std::ostream& out ) const
{
   const std::string log = to_string();
   out.write( log.data(), static_cast< std::streamsize >( log.size() ) );
   if( !out ) {
      throw std::runtime_error( "benchlog::log_writer: cannot write the log to the stream" );
   }
}

void log_writer::write_file( const std::string& path ) const
{
   const std::string log = to_string();
   // Beside the target, synced, renamed over it, the directory synced (tests/durability).
   detail::atomic_file file( path );
   if( !file.ok() || !file.write( log ) || !file.commit() ) {
      throw std::runtime_error( "benchlog::log_writer: " + file.error() );
   }
}

}  // namespace benchlog
