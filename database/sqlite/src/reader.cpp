// The database-to-log mapping (benchlog/sqlite_reader.hpp). Two passes over an
// experiment's runs: planning (constructor) finds the blocks, their run counts and
// the columns that hold a value, keeping only flags; read() pulls the rows again
// and hands each out as it comes.
#include "benchlog/sqlite_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sqlite3.h>

#include "benchlog/document.hpp"
#include "benchlog/reference_schema.hpp"
#include "benchlog/sqlite_connection.hpp"
#include "benchlog/value.hpp"

namespace benchlog::sqlite {

namespace {

struct column {
   std::string name;
   std::string type;
};

// The value as log text that the reference reads back into the same value:
// integers as digits, reals with the shortest text that reads back exactly
// (infinities as 1e999, which SQLite reads as infinite), texts verbatim.
void log_text( const statement& s, int c, std::string& out )
{
   sqlite3_stmt* st = s.get();
   switch( sqlite3_column_type( st, c ) ) {
      case SQLITE_NULL:
         out.clear();
         return;
      case SQLITE_INTEGER:
         out = std::to_string( sqlite3_column_int64( st, c ) );
         return;
      case SQLITE_FLOAT: {
         const double v = sqlite3_column_double( st, c );
         if( std::isinf( v ) ) {
            out = v > 0 ? "1e999" : "-1e999";
            return;
         }
         char buffer[ 32 ];
         out = format_shortest( v, buffer );
         return;
      }
      default:
         out = s.text_view( c );
   }
}

std::string log_text( const statement& s, int c )
{
   std::string out;
   log_text( s, c, out );
   return out;
}

bool is_null( const statement& s, int c )
{
   return sqlite3_column_type( s.get(), c ) == SQLITE_NULL;
}

std::vector< column > columns_of( sqlite3* db, const std::string& table, const char* skip1, const char* skip2 = "", const char* skip3 = "" )
{
   std::vector< column > out;
   for( auto& c : table_columns( db, table ) ) {
      if( c.name != skip1 && c.name != skip2 && c.name != skip3 ) {
         out.push_back( column{ std::move( c.name ), std::move( c.type ) } );
      }
   }
   return out;
}

// "solution_length" -> "solution length": the reference joins words by '_', so
// both spellings give the same column; OMPL writes words.
std::string property_of_column( const std::string& name )
{
   std::string out = name;
   std::replace( out.begin(), out.end(), '_', ' ' );
   // Leading, trailing or doubled '_' would not survive as spaces.
   if( out.empty() || out.front() == ' ' || out.back() == ' ' || out.find( "  " ) != std::string::npos ) {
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

std::string quoted_list( const std::vector< column >& columns )
{
   std::string out;
   for( const auto& c : columns ) {
      out += ", " + quote( c.name );
   }
   return out;
}

// One planner block: consecutive runs (in id order) of one plannerConfigs row.
struct block_plan {
   std::int64_t config = 0;
   std::int64_t first_run = 0;   // id of its first run
   std::size_t runs = 0;         // 0: a config no run refers to (an empty block)
   std::vector< bool > used;     // run columns written
   bool progress = false;
   std::vector< bool > progress_used;
};

struct experiment_plan {
   std::int64_t rowid = 0;
   std::vector< block_plan > blocks;
};

struct config {
   std::string name;
   std::string settings;
};

}  // namespace

struct document_reader::impl {
   connection db;
   std::vector< column > experiment_columns;
   std::vector< column > run_columns;        // after id, experimentid, plannerid
   std::vector< column > progress_columns;   // after runid (time included)
   bool have_progress = false;
   std::vector< enum_decl > enums;
   std::map< std::int64_t, config > configs;
   std::map< std::int64_t, std::pair< std::int64_t, std::int64_t > > ranges;   // experimentid: first and last run id
   std::vector< experiment_entry > entries;
   std::vector< experiment_plan > plans;
   std::string select_experiment;
   std::string select_runs;
   std::string select_progress;

   explicit impl( const std::string& path ) : db( open( path ) ) {}

   static connection open( const std::string& path )
   {
      std::error_code ec;
      if( !std::filesystem::is_regular_file( path, ec ) ) {
         throw storage::database_error( "cannot open " + path + ": no such file" );
      }
      return connection( path, untrusted_read_only() );
   }

   void read_schema()
   {
      sqlite3* h = db.get();
      for( const char* t : { "experiments", "plannerConfigs", "runs" } ) {
         if( !has_table( h, t ) ) {
            throw storage::database_error( std::string( "not a benchmark database: no table '" ) + t + "'" );
         }
      }
      experiment_columns = columns_of( h, "experiments", "" );
      run_columns = columns_of( h, "runs", "id", "experimentid", "plannerid" );
      have_progress = has_table( h, "progress" );
      if( have_progress ) {
         progress_columns = columns_of( h, "progress", "runid" );
      }
      // Enums in the order the reference inserted them.
      if( has_table( h, "enums" ) ) {
         statement s( h, "SELECT name, value, description FROM enums ORDER BY rowid" );
         std::map< std::string, std::map< std::int64_t, std::string > > values;
         while( s.step() ) {
            const std::string name = s.text( 0 );
            if( values.find( name ) == values.end() ) {
               enums.push_back( enum_decl{ name, {}, {} } );
            }
            values[ name ][ s.int64( 1 ) ] = s.text( 2 );
         }
         for( auto& e : enums ) {
            for( auto& [ value, description ] : values[ e.name ] ) {
               e.values.push_back( std::move( description ) );
            }
         }
      }
      statement s( h, "SELECT id, name, settings FROM plannerConfigs" );
      while( s.step() ) {
         configs[ s.int64( 0 ) ] = config{ s.text( 1 ), s.text( 2 ) };
      }
      select_experiment = "SELECT rowid";
      for( const auto& c : experiment_columns ) {
         select_experiment += ", " + quote( c.name );
      }
      select_experiment += " FROM experiments";
      // Runs have no index on experimentid: the id range of each experiment (one pass
      // in rowid order) keeps a reading of many experiments from scanning all runs for each.
      select_runs = "SELECT id, plannerid" + quoted_list( run_columns ) + " FROM runs WHERE experimentid = ?1 AND id BETWEEN ?2 AND ?3 ORDER BY id";
      select_progress = "SELECT runid" + quoted_list( progress_columns ) + " FROM progress WHERE runid IN (SELECT id FROM runs WHERE experimentid = ?1 AND id BETWEEN ?2 AND ?3) ORDER BY runid, rowid";
      statement ids( h, "SELECT experimentid, id FROM runs" );
      while( ids.step() ) {
         const std::int64_t id = ids.int64( 1 );
         const auto [ it, added ] = ranges.try_emplace( ids.int64( 0 ), id, id );
         if( !added ) {
            it->second.first = std::min( it->second.first, id );
            it->second.second = std::max( it->second.second, id );
         }
      }
   }

   // The runs (or progress rows) of experiment `id`, bound to `s`.
   void bind_experiment( statement& s, std::int64_t id ) const
   {
      const auto it = ranges.find( id );
      s.bind( 1, id );
      s.bind( 2, it == ranges.end() ? std::int64_t( 1 ) : it->second.first );
      s.bind( 3, it == ranges.end() ? std::int64_t( 0 ) : it->second.second );
   }

   // The blocks of one experiment and the columns each writes; `first`: this is the
   // first block of the whole reading, which declares every column (so that merging
   // creates every column in the original order).
   experiment_plan plan( std::int64_t rowid, std::int64_t id, bool& first ) const
   {
      experiment_plan out;
      out.rowid = rowid;
      statement runs( db.get(), select_runs );
      bind_experiment( runs, id );
      while( runs.step() ) {
         const std::int64_t planner = runs.int64( 1 );
         if( out.blocks.empty() || out.blocks.back().config != planner ) {
            block_plan b;
            b.config = planner;
            b.first_run = runs.int64( 0 );
            b.used.assign( run_columns.size(), false );
            b.progress_used.assign( progress_columns.size(), false );
            out.blocks.push_back( std::move( b ) );
         }
         auto& b = out.blocks.back();
         ++b.runs;
         for( std::size_t c = 0; c < run_columns.size(); ++c ) {
            if( !b.used[ c ] && !is_null( runs, int( c + 2 ) ) ) {
               b.used[ c ] = true;
            }
         }
      }
      for( const auto& b : out.blocks ) {
         if( configs.find( b.config ) == configs.end() ) {
            throw storage::database_error( "run " + std::to_string( b.first_run ) + " refers to planner " + std::to_string( b.config ) + ", which plannerConfigs does not have" );
         }
      }
      if( have_progress && !out.blocks.empty() ) {
         statement progress( db.get(), select_progress );
         bind_experiment( progress, id );
         while( progress.step() ) {
            const std::int64_t run = progress.int64( 0 );
            // The block of this run: the last that starts at or before it.
            auto it = std::upper_bound( out.blocks.begin(), out.blocks.end(), run, []( std::int64_t r, const block_plan& b ) { return r < b.first_run; } );
            auto& b = *( it == out.blocks.begin() ? it : it - 1 );
            b.progress = true;
            for( std::size_t c = 0; c < progress_columns.size(); ++c ) {
               if( !b.progress_used[ c ] && !is_null( progress, int( c + 1 ) ) ) {
                  b.progress_used[ c ] = true;
               }
            }
         }
      }
      for( auto& b : out.blocks ) {
         if( first ) {
            b.used.assign( run_columns.size(), true );
            b.progress = b.progress || progress_columns.size() > 1;
            b.progress_used.assign( progress_columns.size(), true );
            first = false;
         }
         for( std::size_t c = 0; c < progress_columns.size(); ++c ) {
            if( progress_columns[ c ].name == "time" ) {
               b.progress_used[ c ] = true;
            }
         }
      }
      return out;
   }

   // A plannerConfigs row that no run refers to is left by a planner block with no
   // runs: it goes back as an empty block after the block of the config created
   // just before it, where the reference met it.
   void place_orphans()
   {
      if( plans.empty() ) {
         return;
      }
      std::set< std::int64_t > placed;
      for( const auto& e : plans ) {
         for( const auto& b : e.blocks ) {
            placed.insert( b.config );
         }
      }
      for( const auto& [ id, c ] : configs ) {
         if( placed.count( id ) > 0 ) {
            continue;
         }
         std::size_t doc = 0;
         std::size_t at = 0;   // insert before this block
         std::int64_t best = -1;
         for( std::size_t d = 0; d < plans.size(); ++d ) {
            for( std::size_t b = 0; b < plans[ d ].blocks.size(); ++b ) {
               const std::int64_t config = plans[ d ].blocks[ b ].config;
               if( config < id && config > best ) {
                  best = config;
                  doc = d;
                  at = b + 1;
               }
            }
         }
         block_plan empty;
         empty.config = id;
         auto& blocks = plans[ doc ].blocks;
         blocks.insert( blocks.begin() + std::ptrdiff_t( at ), std::move( empty ) );
         placed.insert( id );
      }
   }

   preamble preamble_of( std::int64_t rowid ) const
   {
      statement s( db.get(), select_experiment + " WHERE rowid = ?" );
      s.bind( 1, rowid );
      preamble pre;
      if( !s.step() ) {
         throw storage::database_error( "experiment row " + std::to_string( rowid ) + " is gone" );
      }
      std::string setup;
      for( std::size_t k = 0; k < experiment_columns.size(); ++k ) {
         const int c = int( k + 1 );
         const std::string& name = experiment_columns[ k ].name;
         const bool null = is_null( s, c );
         const std::string value = log_text( s, c );
         if( name == "id" ) {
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
               reference_schema::version_parts parts = reference_schema::parse_version_text( value );
               pre.library = text_line{ std::move( parts.library ), {} };
               pre.version = text_line{ std::move( parts.version ), {} };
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
         }
         else if( !null ) {
            // An experiment property: its column is all that is left of its name. NULL:
            // the column came from another log (and "name TYPE = " would not read back).
            pre.experiment_properties.push_back( experiment_property{ name, experiment_columns[ k ].type, value, {} } );
         }
      }
      pre.setup = multi_line_block{ setup, {} };
      for( auto* block : { &*pre.setup, pre.cpuinfo ? &*pre.cpuinfo : nullptr } ) {
         if( block != nullptr && !block->text.empty() && block->text.back() != '\n' ) {
            block->text += '\n';   // "|>>>" must start its own line
         }
      }
      pre.experiment_property_count = count( pre.experiment_properties.size(), "experiment properties" );
      pre.enums = enums;
      pre.enum_count = count( enums.size(), enums.size() == 1 ? "enum type" : "enum types" );
      return pre;
   }

   planner_header header_of( const block_plan& b ) const
   {
      const config& c = configs.at( b.config );
      planner_header h;
      h.name.value = c.name;
      h.common = settings_of( c.settings );
      h.common_count = count( h.common.size(), "common properties" );
      std::size_t used = 0;
      for( std::size_t k = 0; k < b.used.size(); ++k ) {
         if( b.used[ k ] ) {
            h.properties.push_back( property_decl{ property_of_column( run_columns[ k ].name ), run_columns[ k ].type, {} } );
            ++used;
         }
      }
      h.property_count = count( used, "properties for each run" );
      h.run_count = count( b.runs, "runs" );
      return h;
   }

   progress_header progress_header_of( const block_plan& b ) const
   {
      progress_header h;
      for( std::size_t k = 0; k < b.progress_used.size(); ++k ) {
         if( b.progress_used[ k ] ) {
            h.properties.push_back( property_decl{ property_of_column( progress_columns[ k ].name ), progress_columns[ k ].type, {} } );
         }
      }
      h.property_count = count( h.properties.size(), "progress properties for each run" );
      h.run_count = count( b.runs, "runs" );
      return h;
   }

   void read( std::size_t k, handler& h, const std::string& name, bool rows ) const
   {
      const experiment_plan& e = plans.at( k );
      preamble pre = preamble_of( e.rowid );
      pre.planner_count = count( e.blocks.size(), "planners" );
      h.on_begin( name, std::string_view() );
      h.on_preamble( pre, dialect::ompl );
      std::unique_ptr< statement > runs;
      std::unique_ptr< statement > progress;
      bool progress_row = false;   // `progress` holds a row not handed out yet
      if( rows ) {
         runs = std::make_unique< statement >( db.get(), select_runs );
         bind_experiment( *runs, entries[ k ].id );
         if( have_progress ) {
            progress = std::make_unique< statement >( db.get(), select_progress );
            bind_experiment( *progress, entries[ k ].id );
            progress_row = progress->step();
         }
      }
      std::vector< std::string > texts( run_columns.size() );
      std::vector< std::string_view > cells;
      std::vector< std::int64_t > ids;
      std::vector< std::vector< std::string > > sample_texts;
      std::vector< std::vector< std::string_view > > samples;
      for( const auto& b : e.blocks ) {
         h.on_planner_begin( header_of( b ) );
         ids.clear();
         for( std::size_t i = 0; rows && i < b.runs; ++i ) {
            if( !runs->step() ) {
               throw storage::database_error( "the runs changed while they were read" );
            }
            ids.push_back( runs->int64( 0 ) );
            cells.clear();
            for( std::size_t c = 0; c < run_columns.size(); ++c ) {
               if( b.used[ c ] ) {
                  log_text( *runs, int( c + 2 ), texts[ c ] );
                  cells.push_back( texts[ c ] );
               }
            }
            run_view row;
            row.index = i;
            row.cells = &cells;
            h.on_run( row );
         }
         if( b.progress ) {
            h.on_progress_begin( progress_header_of( b ) );
            for( std::size_t i = 0; rows && i < b.runs; ++i ) {
               std::size_t n = 0;
               while( progress_row && progress->int64( 0 ) == ids[ i ] ) {
                  if( sample_texts.size() <= n ) {
                     sample_texts.resize( n + 1 );
                  }
                  auto& values = sample_texts[ n ];
                  values.clear();
                  for( std::size_t c = 0; c < progress_columns.size(); ++c ) {
                     if( b.progress_used[ c ] ) {
                        values.push_back( log_text( *progress, int( c + 1 ) ) );
                     }
                  }
                  ++n;
                  progress_row = progress->step();
               }
               samples.resize( n );
               for( std::size_t s = 0; s < n; ++s ) {
                  samples[ s ].assign( sample_texts[ s ].begin(), sample_texts[ s ].end() );
               }
               progress_run_view row;
               row.index = i;
               row.samples = &samples;
               h.on_progress_run( row );
            }
         }
         h.on_planner_end( position{} );
      }
      h.on_end( layout{} );
   }
};

document_reader::document_reader( const std::string& path, const read_options& options ) : m( std::make_unique< impl >( path ) )
{
   m->read_schema();
   std::string select = "SELECT rowid, id";
   const bool have_name = std::any_of( m->experiment_columns.begin(), m->experiment_columns.end(), []( const column& c ) { return c.name == "name"; } );
   select += have_name ? ", name" : ", ''";
   select += " FROM experiments ORDER BY id";
   statement s( m->db.get(), select );
   bool first = true;
   while( s.step() ) {
      experiment_entry entry{ s.int64( 1 ), log_text( s, 2 ) };
      if( !options.experiment.empty() && entry.name != options.experiment ) {
         continue;
      }
      m->plans.push_back( m->plan( s.int64( 0 ), entry.id, first ) );
      m->entries.push_back( std::move( entry ) );
   }
   if( options.experiment.empty() ) {
      m->place_orphans();
   }
}

document_reader::~document_reader() = default;

const std::vector< experiment_entry >& document_reader::experiments() const noexcept
{
   return m->entries;
}

void document_reader::read( std::size_t k, handler& h, const std::string& name ) const
{
   m->read( k, h, name, true );
}

void document_reader::read_headers( std::size_t k, handler& h, const std::string& name ) const
{
   m->read( k, h, name, false );
}

document document_reader::read_document( std::size_t k ) const
{
   document_builder builder;
   read( k, builder );
   return std::move( builder.result() );
}

void read_documents( const std::string& path, const read_options& options, const std::function< void( const experiment_entry&, document&& ) >& callback )
{
   const document_reader reader( path, options );
   for( std::size_t k = 0; k < reader.experiments().size(); ++k ) {
      callback( reader.experiments()[ k ], reader.read_document( k ) );
   }
}

}  // namespace benchlog::sqlite
