// The writer API's output: the recorded experiment as a log in OMPL's layout
// (log_writer::to_string), checked by the validator, and written to a stream or
// a file.
#include "benchlog/log_writer.hpp"

#include "log_writer_data.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <map>
#include <optional>
#include <ostream>
#include <random>
#include <stdexcept>
#include <tuple>
#include <unistd.h>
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
   const std::size_t slash = path.rfind( '/' );
   const std::string dir = slash == std::string::npos ? std::string( "." ) : path.substr( 0, slash + 1 );
   const std::string base = slash == std::string::npos ? path : path.substr( slash + 1 );
   // A fresh name beside the target, created exclusively, so that the rename is atomic.
   std::random_device entropy;
   std::string temp;
   int fd = -1;
   for( int attempt = 0; attempt < 16 && fd < 0; ++attempt ) {
      char suffix[ 16 ];
      std::snprintf( suffix, sizeof( suffix ), "%08x", entropy() );
      temp = ( slash == std::string::npos ? std::string() : dir ) + "." + base + ".tmp-" + suffix;
      fd = ::open( temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666 );
      if( fd < 0 && errno != EEXIST ) {
         break;
      }
   }
   if( fd < 0 ) {
      throw std::runtime_error( "benchlog::log_writer: cannot create a file in " + dir + ": " + std::strerror( errno ) );
   }
   const auto fail = [ & ]( const std::string& what ) {
      const int error = errno;
      ::close( fd );
      std::remove( temp.c_str() );
      throw std::runtime_error( "benchlog::log_writer: cannot write " + what + ": " + std::strerror( error ) );
   };
   std::size_t done = 0;
   while( done < log.size() ) {
      const ssize_t n = ::write( fd, log.data() + done, log.size() - done );
      if( n < 0 ) {
         if( errno == EINTR ) {
            continue;
         }
         fail( path );
      }
      done += std::size_t( n );
   }
   // Durable before visible: the rename must not expose an unwritten file.
   if( ::fsync( fd ) != 0 ) {
      fail( path );
   }
   if( ::close( fd ) != 0 ) {
      const int error = errno;
      std::remove( temp.c_str() );
      throw std::runtime_error( "benchlog::log_writer: cannot write " + path + ": " + std::strerror( error ) );
   }
   if( std::rename( temp.c_str(), path.c_str() ) != 0 ) {
      const int error = errno;
      std::remove( temp.c_str() );
      throw std::runtime_error( "benchlog::log_writer: cannot create " + path + ": " + std::strerror( error ) );
   }
   // The rename is durable once the directory is (tests/durability: without this a
   // power cut after write() returned could bring the old file back).
   if( const int dfd = ::open( dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC ); dfd >= 0 ) {
      ::fsync( dfd );
      ::close( dfd );
   }
}

}  // namespace benchlog
