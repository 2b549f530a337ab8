// benchlog export DB --to log|json|csv -o DIR [--experiment NAME]: a database of
// ompl_benchmark_statistics (or benchlog merge) written back out, one log per
// experiment in OMPL's layout, such that merging the logs into a fresh database
// gives the same database (spec/json.md, "Databases").
#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <ostream>
#include <sqlite3.h>

#include "benchlog/csv.hpp"
#include "benchlog/json.hpp"
#include "benchlog/sqlite_connection.hpp"
#include "benchlog/value.hpp"
#include "benchlog/writer.hpp"
#include "command.hpp"
#include "output.hpp"
#include "postgres_cli.hpp"

namespace benchlog::cli {

namespace {

struct database_error {
   std::string message;
};

class database {
public:
   explicit database( const std::string& path ) : m_connection( open( path ) ) {}
   sqlite3* handle() const noexcept { return m_connection.get(); }

private:
   static sqlite::connection open( const std::string& path )
   {
      std::error_code ec;
      if( !std::filesystem::is_regular_file( path, ec ) ) {
         throw database_error{ "cannot open " + path + ": no such file" };
      }
      try {
         return sqlite::connection( path, sqlite::untrusted_read_only() );
      }
      catch( const sqlite::error& e ) {
         throw database_error{ e.what() };
      }
   }
   sqlite::connection m_connection;
};

class statement {
public:
   statement( const database& db, const std::string& sql ) : m_db( db.handle() )
   {
      if( sqlite3_prepare_v2( m_db, sql.c_str(), -1, &m_stmt, nullptr ) != SQLITE_OK ) {
         throw database_error{ std::string( sqlite3_errmsg( m_db ) ) + " (in: " + sql + ")" };
      }
   }
   ~statement() { sqlite3_finalize( m_stmt ); }
   statement( const statement& ) = delete;
   statement& operator=( const statement& ) = delete;

   void bind( int index, std::int64_t v ) { sqlite3_bind_int64( m_stmt, index, v ); }
   bool step()
   {
      const int rc = sqlite3_step( m_stmt );
      if( rc == SQLITE_ROW ) {
         return true;
      }
      if( rc != SQLITE_DONE ) {
         throw database_error{ sqlite3_errmsg( m_db ) };
      }
      return false;
   }
   void reset() { sqlite3_reset( m_stmt ); }
   int columns() const { return sqlite3_column_count( m_stmt ); }
   bool null( int c ) const { return sqlite3_column_type( m_stmt, c ) == SQLITE_NULL; }
   std::int64_t integer( int c ) const { return sqlite3_column_int64( m_stmt, c ); }
   std::string text( int c ) const
   {
      const auto* p = sqlite3_column_text( m_stmt, c );
      return p == nullptr ? std::string() : std::string( reinterpret_cast< const char* >( p ), std::size_t( sqlite3_column_bytes( m_stmt, c ) ) );
   }

   // The value as log text that the reference reads back into the same value:
   // integers as digits, reals with the shortest text that reads back exactly
   // (infinities as 1e999, which SQLite reads as infinite), texts verbatim.
   std::string log_text( int c ) const
   {
      switch( sqlite3_column_type( m_stmt, c ) ) {
         case SQLITE_NULL:
            return std::string();
         case SQLITE_INTEGER:
            return std::to_string( sqlite3_column_int64( m_stmt, c ) );
         case SQLITE_FLOAT: {
            const double v = sqlite3_column_double( m_stmt, c );
            if( std::isinf( v ) ) {
               return v > 0 ? "1e999" : "-1e999";
            }
            char buffer[ 32 ];
            return std::string( format_shortest( v, buffer ) );
         }
         default:
            return text( c );
      }
   }

private:
   sqlite3* m_db;
   sqlite3_stmt* m_stmt = nullptr;
};

std::string quote_identifier( const std::string& name )
{
   std::string out = "\"";
   for( char c : name ) {
      out += c;
      if( c == '"' ) {
         out += '"';
      }
   }
   return out + '"';
}

struct column {
   std::string name;
   std::string type;
};

std::vector< column > columns_of( const database& db, const std::string& table )
{
   std::vector< column > out;
   statement s( db, "PRAGMA table_info(" + quote_identifier( table ) + ")" );
   while( s.step() ) {
      out.push_back( column{ s.text( 1 ), s.text( 2 ) } );
   }
   return out;
}

bool has_table( const database& db, const std::string& table )
{
   statement s( db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = '" + table + "'" );
   return s.step();
}

// "solution_length" -> "solution length": the reference joins words by '_', so
// both spellings give the same column; OMPL writes words.
std::string property_of_column( const std::string& name )
{
   std::string out = name;
   std::replace( out.begin(), out.end(), '_', ' ' );
   // Leading, trailing or doubled '_' would not survive as spaces.
   if( out.front() == ' ' || out.back() == ' ' || out.find( "  " ) != std::string::npos ) {
      return name;
   }
   return out;
}

// plannerConfigs.settings = each "<name> = <value>\n" line followed by ';'.
std::vector< common_property > settings_of( const std::string& settings )
{
   std::vector< common_property > out;
   std::size_t at = 0;
   while( at < settings.size() ) {
      std::size_t end = settings.find( "\n;", at );
      const bool last = end == std::string::npos;
      std::string line = settings.substr( at, last ? std::string::npos : end - at );
      at = last ? settings.size() : end + 2;
      if( last && !line.empty() && line.back() == ';' ) {
         line.pop_back();
      }
      const std::size_t eq = line.find( " = " );
      common_property p;
      if( eq == std::string::npos ) {
         p.name = line;
      }
      else {
         p.name = line.substr( 0, eq );
         p.value = line.substr( eq + 3 );
      }
      out.push_back( std::move( p ) );
   }
   return out;
}

count_line count( std::size_t n, std::string_view words )
{
   return count_line{ std::to_string( n ), std::string( words ), {} };
}

struct exported {
   std::int64_t id;
   document doc;
   std::vector< std::int64_t > configs;   // plannerConfigs id of each planner block
};

planner empty_block( const std::pair< std::string, std::string >& config )
{
   planner p;
   p.header.name.value = config.first;
   p.header.common = settings_of( config.second );
   p.header.common_count = count( p.header.common.size(), "common properties" );
   p.header.property_count = count( 0, "properties for each run" );
   p.header.run_count = count( 0, "runs" );
   return p;
}

// A planner block with no runs leaves a plannerConfigs row that no run refers
// to: it goes back as an empty block after the block of the config created
// just before it, where the reference met it.
void place_orphans( std::vector< exported >& experiments, const std::map< std::int64_t, std::pair< std::string, std::string > >& configs )
{
   if( experiments.empty() ) {
      return;
   }
   std::set< std::int64_t > placed;
   for( const auto& e : experiments ) {
      placed.insert( e.configs.begin(), e.configs.end() );
   }
   for( const auto& [ id, config ] : configs ) {
      if( placed.count( id ) > 0 ) {
         continue;
      }
      std::size_t doc = 0;
      std::size_t at = 0;   // insert before this block
      std::int64_t best = -1;
      for( std::size_t d = 0; d < experiments.size(); ++d ) {
         for( std::size_t b = 0; b < experiments[ d ].configs.size(); ++b ) {
            const std::int64_t c = experiments[ d ].configs[ b ];
            if( c < id && c > best ) {
               best = c;
               doc = d;
               at = b + 1;
            }
         }
      }
      auto& e = experiments[ doc ];
      e.doc.planners.insert( e.doc.planners.begin() + std::ptrdiff_t( at ), empty_block( config ) );
      e.configs.insert( e.configs.begin() + std::ptrdiff_t( at ), id );
      e.doc.pre.planner_count = count( e.doc.planners.size(), "planners" );
      placed.insert( id );
   }
}

std::vector< exported > read_database( const database& db, const std::string& only )
{
   for( const char* t : { "experiments", "plannerConfigs", "runs" } ) {
      if( !has_table( db, t ) ) {
         throw database_error{ std::string( "not a benchmark database: no table '" ) + t + "'" };
      }
   }
   const auto experiment_columns = columns_of( db, "experiments" );
   const auto run_columns_all = columns_of( db, "runs" );
   std::vector< column > run_columns;   // after id, experimentid, plannerid
   for( const auto& c : run_columns_all ) {
      if( c.name != "id" && c.name != "experimentid" && c.name != "plannerid" ) {
         run_columns.push_back( c );
      }
   }
   const bool have_progress = has_table( db, "progress" );
   std::vector< column > progress_columns;   // after runid (time included)
   if( have_progress ) {
      for( const auto& c : columns_of( db, "progress" ) ) {
         if( c.name != "runid" ) {
            progress_columns.push_back( c );
         }
      }
   }

   // Enums in the order the reference inserted them.
   std::vector< enum_decl > enums;
   if( has_table( db, "enums" ) ) {
      statement s( db, "SELECT name, value, description FROM enums ORDER BY rowid" );
      std::map< std::string, std::map< std::int64_t, std::string > > values;
      while( s.step() ) {
         const std::string name = s.text( 0 );
         if( values.find( name ) == values.end() ) {
            enums.push_back( enum_decl{ name, {}, {} } );
         }
         values[ name ][ s.integer( 1 ) ] = s.text( 2 );
      }
      for( auto& e : enums ) {
         for( auto& [ value, description ] : values[ e.name ] ) {
            e.values.push_back( std::move( description ) );
         }
      }
   }

   std::map< std::int64_t, std::pair< std::string, std::string > > planner_configs;
   {
      statement s( db, "SELECT id, name, settings FROM plannerConfigs" );
      while( s.step() ) {
         planner_configs[ s.integer( 0 ) ] = { s.text( 1 ), s.text( 2 ) };
      }
   }

   std::string select_runs = "SELECT id, plannerid";
   for( const auto& c : run_columns ) {
      select_runs += ", " + quote_identifier( c.name );
   }
   select_runs += " FROM runs WHERE experimentid = ? ORDER BY id";
   statement runs( db, select_runs );
   std::string select_progress = "SELECT runid";
   for( const auto& c : progress_columns ) {
      select_progress += ", " + quote_identifier( c.name );
   }
   select_progress += " FROM progress WHERE runid IN (SELECT id FROM runs WHERE experimentid = ?) ORDER BY runid, rowid";
   std::unique_ptr< statement > progress;
   if( have_progress ) {
      progress = std::make_unique< statement >( db, select_progress );
   }

   std::vector< exported > out;
   std::string select_experiments = "SELECT";
   for( std::size_t k = 0; k < experiment_columns.size(); ++k ) {
      select_experiments += ( k > 0 ? ", " : " " ) + quote_identifier( experiment_columns[ k ].name );
   }
   select_experiments += " FROM experiments ORDER BY id";
   statement experiments( db, select_experiments );
   bool first_block = true;   // the first planner block declares every column
   while( experiments.step() ) {
      exported e;
      document& doc = e.doc;
      auto& pre = doc.pre;
      doc.detected = dialect::ompl;
      std::string setup;
      bool have_setup = false;
      for( int k = 0; k < experiments.columns(); ++k ) {
         const std::string& name = experiment_columns[ std::size_t( k ) ].name;
         const bool null = experiments.null( k );
         const std::string value = experiments.log_text( k );
         if( name == "id" ) {
            e.id = experiments.integer( k );
         }
         else if( name == "name" ) {
            pre.experiment.value = value;
         }
         else if( name == "totaltime" ) {
            pre.total_time.value = null ? "0" : value;
         }
         else if( name == "timelimit" ) {
            pre.time_limit.value = null ? "0" : value;
         }
         else if( name == "memorylimit" ) {
            if( !null ) {
               pre.memory_limit = text_line{ value, {} };
            }
         }
         else if( name == "runcount" ) {
            // -1: the log had no "<n> runs per planner" line.
            if( !null && value != "-1" ) {
               pre.run_count = text_line{ value, {} };
            }
         }
         else if( name == "version" ) {
            // "<library> <version>"; "OMPL version" is the reference's reading of an empty version.
            if( !null ) {
               const std::size_t space = value.rfind( ' ' );
               pre.library = text_line{ space == std::string::npos ? value : value.substr( 0, space ), {} };
               const std::string v = space == std::string::npos ? std::string() : value.substr( space + 1 );
               pre.version = text_line{ v == "version" ? std::string() : v, {} };
            }
         }
         else if( name == "hostname" ) {
            pre.hostname.value = value;
         }
         else if( name == "cpuinfo" ) {
            if( !null ) {
               pre.cpuinfo = multi_line_block{ value, {} };
            }
         }
         else if( name == "date" ) {
            pre.date.value = value;
         }
         else if( name == "seed" ) {
            if( !null ) {
               pre.seed = text_line{ value, {} };
            }
         }
         else if( name == "setup" ) {
            setup = value;
            have_setup = true;
         }
         else if( !null ) {
            // An experiment property: its column is all that is left of its name. NULL:
            // the column came from another log (and "name TYPE = " would not read back).
            pre.experiment_properties.push_back( experiment_property{ name, experiment_columns[ std::size_t( k ) ].type, value, {} } );
         }
      }
      if( !only.empty() && pre.experiment.value != only ) {
         continue;
      }
      (void)have_setup;
      pre.setup = multi_line_block{ setup, {} };
      for( auto* block : { &*pre.setup, pre.cpuinfo ? &*pre.cpuinfo : nullptr } ) {
         if( block != nullptr && !block->text.empty() && block->text.back() != '\n' ) {
            block->text += '\n';   // "|>>>" must start its own line
         }
      }
      pre.experiment_property_count = count( pre.experiment_properties.size(), "experiment properties" );
      pre.enums = enums;
      pre.enum_count = count( enums.size(), enums.size() == 1 ? "enum type" : "enum types" );

      // Runs in id order; consecutive runs of one planner are one block.
      struct row {
         std::int64_t id;
         std::vector< std::string > values;
         std::vector< bool > null;
      };
      std::vector< std::pair< std::int64_t, std::vector< row > > > blocks;
      runs.reset();
      runs.bind( 1, e.id );
      while( runs.step() ) {
         row r;
         r.id = runs.integer( 0 );
         const std::int64_t planner = runs.integer( 1 );
         for( std::size_t c = 0; c < run_columns.size(); ++c ) {
            r.null.push_back( runs.null( int( c + 2 ) ) );
            r.values.push_back( runs.log_text( int( c + 2 ) ) );
         }
         if( blocks.empty() || blocks.back().first != planner ) {
            blocks.emplace_back( planner, std::vector< row >() );
         }
         blocks.back().second.push_back( std::move( r ) );
      }
      // Progress rows by run id.
      std::map< std::int64_t, std::vector< row > > samples;
      if( progress ) {
         progress->reset();
         progress->bind( 1, e.id );
         while( progress->step() ) {
            row r;
            r.id = progress->integer( 0 );
            for( std::size_t c = 0; c < progress_columns.size(); ++c ) {
               r.null.push_back( progress->null( int( c + 1 ) ) );
               r.values.push_back( progress->log_text( int( c + 1 ) ) );
            }
            samples[ r.id ].push_back( std::move( r ) );
         }
      }

      for( const auto& [ planner_id, rows ] : blocks ) {
         planner p;
         const auto config = planner_configs.find( planner_id );
         if( config == planner_configs.end() ) {
            throw database_error{ "run " + std::to_string( rows.front().id ) + " refers to planner " + std::to_string( planner_id ) + ", which plannerConfigs does not have" };
         }
         p.header.name.value = config->second.first;
         p.header.common = settings_of( config->second.second );
         p.header.common_count = count( p.header.common.size(), "common properties" );
         // The columns this block has values in; all of them in the first block,
         // so that merging creates every column in the original order.
         std::vector< std::size_t > used;
         for( std::size_t c = 0; c < run_columns.size(); ++c ) {
            bool any = first_block;
            for( std::size_t r = 0; !any && r < rows.size(); ++r ) {
               any = !rows[ r ].null[ c ];
            }
            if( any ) {
               used.push_back( c );
               p.header.properties.push_back( property_decl{ property_of_column( run_columns[ c ].name ), run_columns[ c ].type, {} } );
            }
         }
         p.header.property_count = count( used.size(), "properties for each run" );
         p.header.run_count = count( rows.size(), "runs" );
         bool has_progress = first_block && progress_columns.size() > 1;
         for( const auto& r : rows ) {
            benchlog::run cells;
            for( std::size_t c : used ) {
               cells.values.push_back( r.values[ c ] );
            }
            p.runs.push_back( std::move( cells ) );
            has_progress = has_progress || samples.count( r.id ) > 0;
         }
         if( has_progress ) {
            std::vector< std::size_t > pused;
            progress_block block;
            for( std::size_t c = 0; c < progress_columns.size(); ++c ) {
               bool any = first_block || progress_columns[ c ].name == "time";
               for( std::size_t r = 0; !any && r < rows.size(); ++r ) {
                  const auto it = samples.find( rows[ r ].id );
                  for( std::size_t s = 0; !any && it != samples.end() && s < it->second.size(); ++s ) {
                     any = !it->second[ s ].null[ c ];
                  }
               }
               if( any ) {
                  pused.push_back( c );
                  block.header.properties.push_back( property_decl{ property_of_column( progress_columns[ c ].name ), progress_columns[ c ].type, {} } );
               }
            }
            block.header.property_count = count( pused.size(), "progress properties for each run" );
            block.header.run_count = count( rows.size(), "runs" );
            for( const auto& r : rows ) {
               progress_run pr;
               if( const auto it = samples.find( r.id ); it != samples.end() ) {
                  for( const auto& s : it->second ) {
                     progress_sample values;
                     for( std::size_t c : pused ) {
                        values.push_back( s.values[ c ] );
                     }
                     pr.samples.push_back( std::move( values ) );
                  }
               }
               block.runs.push_back( std::move( pr ) );
            }
            p.progress = std::move( block );
         }
         first_block = false;
         doc.planners.push_back( std::move( p ) );
         e.configs.push_back( planner_id );
      }
      pre.planner_count = count( doc.planners.size(), "planners" );
      out.push_back( std::move( e ) );
   }
   if( only.empty() ) {
      place_orphans( out, planner_configs );
   }
   return out;
}

// A file name from an experiment name: letters, digits, '.', '-' and '_' kept.
std::string file_stem( std::int64_t id, std::size_t width, const std::string& name )
{
   std::string number = std::to_string( id );
   if( number.size() < width ) {
      number.insert( 0, width - number.size(), '0' );
   }
   std::string clean;
   for( char c : name ) {
      const bool keep = ( c >= 'a' && c <= 'z' ) || ( c >= 'A' && c <= 'Z' ) || ( c >= '0' && c <= '9' ) || c == '.' || c == '-' || c == '_';
      clean += keep ? c : '_';
   }
   return number + '_' + ( clean.empty() ? std::string( "experiment" ) : clean );
}

int run_export( const std::vector< std::string >& args, std::ostream& out, std::ostream& err )
{
   CLI::App app( "Write a benchmark database back out as logs, JSON documents or CSV tables.", "benchlog export" );
   std::string path;
   std::string target = "log";
   std::string directory;
   std::string only;
   std::string nonfinite;
   app.add_option( "DB", path, "database written by ompl_benchmark_statistics or benchlog merge" )->required();
   app.add_option( "--to", target, "log (one per experiment), json (one per experiment), csv (runs, progress, experiments, planners) or sqlite (a PostgreSQL DB into the file -o)" )->check( CLI::IsMember( { "log", "json", "csv", "sqlite" } ) );
   app.add_option( "-o,--output", directory, "output directory (created if absent)" )->required();
   app.add_option( "--experiment", only, "only the experiments of this name" );
   app.add_option( "--nonfinite", nonfinite, "NaN and infinity in csv: name (default: NaN, inf, -inf), overflow (NaN, 1e999, -1e999: for DuckDB) or null (empty)" )->check( CLI::IsMember( { "name", "overflow", "null" } ) );
   if( const int status = parse_arguments( app, args, out, err ); status >= 0 ) {
      return status;
   }
   if( !nonfinite.empty() && target != "csv" ) {
      err << "benchlog export: error: --nonfinite needs --to csv\n";
      return exit_usage;
   }
   // PostgreSQL to SQLite (--to sqlite -o FILE): postgres_cli.hpp.
   if( postgres_target( path ) || target == "sqlite" ) {
      return export_postgres( path, target, directory, only, out, err );
   }
   std::vector< exported > experiments;
   try {
      database db( path );
      experiments = read_database( db, only );
   }
   catch( const database_error& e ) {
      err << "benchlog export: error: " << path << ": " << e.message << '\n';
      return exit_io;
   }
   if( !only.empty() && experiments.empty() ) {
      err << "benchlog export: error: " << path << ": no experiment named '" << only << "'\n";
      return exit_invalid;
   }
   std::error_code ec;
   std::filesystem::create_directories( directory, ec );
   if( ec ) {
      err << "benchlog export: error: cannot create " << directory << ": " << ec.message() << '\n';
      return exit_io;
   }
   const std::filesystem::path dir( directory );
   auto write = [ & ]( const std::filesystem::path& file, auto&& body ) {
      atomic_output output( file.string(), out );
      if( output.ok() ) {
         body( output.stream() );
      }
      if( !output.ok() || !output.commit() ) {
         err << "benchlog export: error: " << output.error() << '\n';
         return false;
      }
      return true;
   };
   if( target == "csv" ) {
      std::vector< const document* > docs;
      for( const auto& e : experiments ) {
         docs.push_back( &e.doc );
      }
      for( csv::table t : { csv::table::runs, csv::table::progress, csv::table::experiments, csv::table::planners } ) {
         const bool ok = write( dir / ( std::string( csv::to_string( t ) ) + ".csv" ), [ & ]( std::ostream& os ) {
            csv::writer w( os, t, nonfinite_form_from_string( nonfinite ).value_or( nonfinite_form::name ) );
            w.plan( docs );
            w.write_header();
            for( const auto& e : experiments ) {
               replay( e.doc, w, path );
            }
            w.on_end( layout{} );
         } );
         if( !ok ) {
            return exit_io;
         }
      }
      return exit_ok;
   }
   std::int64_t max_id = 0;
   for( const auto& e : experiments ) {
      max_id = std::max( max_id, e.id );
   }
   const std::size_t width = std::to_string( max_id ).size();
   for( const auto& e : experiments ) {
      const std::string stem = file_stem( e.id, width, e.doc.pre.experiment.value );
      const bool ok = write( dir / ( stem + ( target == "json" ? ".json" : ".log" ) ), [ & ]( std::ostream& os ) {
         if( target == "json" ) {
            json::write_document( e.doc, os );
         }
         else {
            write_log( e.doc, os );
         }
      } );
      if( !ok ) {
         return exit_io;
      }
   }
   return exit_ok;
}

}  // namespace

BENCHLOG_COMMAND( "export", "write a database back out as logs, JSON or CSV", run_export );

}  // namespace benchlog::cli
