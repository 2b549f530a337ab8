#include "store.hpp"

#include "sources.hpp"

#include <sqlite3.h>
#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>

#include "benchlog/backends.hpp"
#include "benchlog/sqlite_connection.hpp"
#include "benchlog/storage.hpp"
#include "identity.hpp"
#include "statistics.hpp"
#include "text.hpp"

namespace benchlog::serve::detail {

namespace {

constexpr double nan = std::numeric_limits< double >::quiet_NaN();

double usable( double v )
{
   return report::detail::is_usable( v ) ? v : nan;
}

}  // namespace

const char* kind_name( attribute_kind k )
{
   switch( k ) {
      case attribute_kind::numeric: return "numeric";
      case attribute_kind::boolean: return "boolean";
      case attribute_kind::enumeration: return "enum";
      case attribute_kind::text: return "text";
      case attribute_kind::empty: return "empty";
   }
   return "numeric";
}

bool version_less( const std::string& a, const std::string& b )
{
   std::size_t i = 0, j = 0;
   while( i < a.size() && j < b.size() ) {
      const bool da = std::isdigit( static_cast< unsigned char >( a[ i ] ) ) != 0;
      const bool db = std::isdigit( static_cast< unsigned char >( b[ j ] ) ) != 0;
      if( da && db ) {
         std::size_t ie = i, je = j;
         while( ie < a.size() && a[ ie ] == '0' ) ++ie;
         while( je < b.size() && b[ je ] == '0' ) ++je;
         std::size_t ae = ie, be = je;
         while( ae < a.size() && std::isdigit( static_cast< unsigned char >( a[ ae ] ) ) ) ++ae;
         while( be < b.size() && std::isdigit( static_cast< unsigned char >( b[ be ] ) ) ) ++be;
         if( ae - ie != be - je ) {
            return ae - ie < be - je;
         }
         const int c = a.compare( ie, ae - ie, b, je, be - je );
         if( c != 0 ) {
            return c < 0;
         }
         i = ae;
         j = be;
         continue;
      }
      if( a[ i ] != b[ j ] ) {
         return static_cast< unsigned char >( a[ i ] ) < static_cast< unsigned char >( b[ j ] );
      }
      ++i;
      ++j;
   }
   return a.size() - i < b.size() - j;
}

const attribute_info* catalog::find_attribute( const std::string& name ) const
{
   for( const auto& a : attributes ) {
      if( a.name == name ) {
         return &a;
      }
   }
   return nullptr;
}

const problem* catalog::find_problem( const std::string& label ) const
{
   for( const auto& p : problems ) {
      if( p.label == label ) {
         return &p;
      }
   }
   return nullptr;
}

namespace {

std::string quote( const std::string& name )
{
   return storage::quote_identifier( name );
}

const char* const fixed_experiment_columns[] = { "id", "name", "totaltime", "timelimit", "memorylimit", "runcount", "version", "hostname", "cpuinfo", "date", "seed", "setup" };

bool is_fixed_experiment_column( const std::string& c )
{
   return std::find_if( std::begin( fixed_experiment_columns ), std::end( fixed_experiment_columns ), [ & ]( const char* f ) { return c == f; } ) != std::end( fixed_experiment_columns );
}

std::string upper( std::string s )
{
   for( auto& ch : s ) {
      ch = static_cast< char >( std::toupper( static_cast< unsigned char >( ch ) ) );
   }
   return s;
}

attribute_kind kind_of_type( const std::string& declared, bool has_enum )
{
   const std::string t = upper( declared );
   if( has_enum || t.find( "ENUM" ) != std::string::npos ) {
      return attribute_kind::enumeration;
   }
   if( t.find( "BOOL" ) != std::string::npos ) {
      return attribute_kind::boolean;
   }
   if( t.find( "CHAR" ) != std::string::npos || t.find( "TEXT" ) != std::string::npos || t.find( "CLOB" ) != std::string::npos || t.find( "STRING" ) != std::string::npos ) {
      return attribute_kind::text;
   }
   return attribute_kind::numeric;
}

double to_number_or_nan( const std::optional< std::string >& s )
{
   return s ? parse_value( *s ) : nan;
}

}  // namespace

// ---------------------------------------------------------------------------

struct store::caches {
   std::shared_ptr< const catalog > cat;
   std::int64_t max_run_id = 0;
   std::shared_ptr< const std::vector< run_block > > runs;
   std::map< std::string, std::shared_ptr< const run_column > > columns;
   std::map< std::pair< std::size_t, std::string >, std::shared_ptr< const progress_rows > > progress;
   std::map< std::string, std::shared_ptr< const void > > memos;
   std::map< std::string, std::shared_ptr< const void > > answers;
   std::size_t answer_bytes = 0;
   std::size_t bytes = 0;
};

store::store( const std::string& target, const limits& l, bool untrusted ) : m_target( target ), m_source( open_source( target, l, untrusted ) )
{
   // The catalog is cheap (no scan of runs): read it now, so that a database that is
   // not a benchmark database fails at start.
   static_cast< void >( get_catalog() );
}

store::~store() = default;

bool store::postgresql() const
{
   return m_source->live();
}

std::shared_ptr< store::caches > store::current()
{
   {
      std::lock_guard< std::mutex > lock( m_state );
      if( m_caches ) {
         return m_caches;
      }
   }
   std::lock_guard< std::mutex > db( m_db );
   {
      std::lock_guard< std::mutex > lock( m_state );
      if( m_caches ) {
         return m_caches;
      }
   }
   auto c = std::make_shared< caches >();
   auto cat = std::make_shared< catalog >();
   source& s = *m_source;

   // Experiments.
   const auto experiment_columns = s.columns( "experiments" );
   if( experiment_columns.empty() ) {
      throw store_error( "not a benchmark database: no table experiments", true );
   }
   std::string select;
   std::vector< std::string > names;
   for( const auto& [ name, type ] : experiment_columns ) {
      select += ( select.empty() ? "" : ", " ) + quote( name );
      names.push_back( name );
      if( !is_fixed_experiment_column( name ) ) {
         cat->parameter_columns.push_back( name );
      }
   }
   std::map< std::int64_t, std::size_t > experiment_index;
   s.query( "SELECT " + select + " FROM experiments ORDER BY 1", {}, [ & ]( const cursor& r ) {
      if( cat->experiments.size() >= 100000 ) {
         throw store_error( "more than 100000 experiments", true );
      }
      experiment_row e;
      std::map< std::string, std::optional< std::string > > cells;
      for( std::size_t i = 0; i < names.size(); ++i ) {
         const int ci = static_cast< int >( i );
         cells[ names[ i ] ] = r.null( ci ) ? std::nullopt : std::optional< std::string >( r.text( ci ) );
      }
      e.id = r.integer( 0 );
      e.name = cells[ "name" ].value_or( "" );
      e.version = cells[ "version" ].value_or( "" );
      e.hostname = cells[ "hostname" ].value_or( "" );
      e.cpuinfo = cells[ "cpuinfo" ].value_or( "" );
      e.date = cells[ "date" ].value_or( "" );
      e.timelimit = to_number_or_nan( cells[ "timelimit" ] );
      e.memorylimit = to_number_or_nan( cells[ "memorylimit" ] );
      const double rc = to_number_or_nan( cells[ "runcount" ] );
      e.runcount = std::isfinite( rc ) ? static_cast< std::int64_t >( rc ) : 0;
      for( const auto& p : cat->parameter_columns ) {
         e.parameters.push_back( cells[ p ] );
      }
      experiment_index[ e.id ] = cat->experiments.size();
      cat->experiments.push_back( std::move( e ) );
   } );

   // Planners, grouped by label.
   std::map< std::string, std::size_t > planner_index;
   std::set< std::string > planner_parameters;
   const auto planner_columns = s.columns( "plannerConfigs" );
   const bool has_settings = std::any_of( planner_columns.begin(), planner_columns.end(), []( const auto& column ) { return column.first == "settings"; } );
   s.query( std::string( "SELECT id, name, " ) + ( has_settings ? "settings" : "NULL" ) + " FROM \"plannerConfigs\" ORDER BY id", {}, [ & ]( const cursor& r ) {
      if( cat->config_planner.size() >= 100000 ) {
         throw store_error( "more than 100000 planner configurations", true );
      }
      const std::string name = r.text( 1 );
      const std::string label = report::detail::planner_label( name );
      auto it = planner_index.find( label );
      if( it == planner_index.end() ) {
         it = planner_index.emplace( label, cat->planners.size() ).first;
         cat->planners.push_back( planner_row{ label, {}, {}, {} } );
      }
      auto& p = cat->planners[ it->second ];
      if( std::find( p.names.begin(), p.names.end(), name ) == p.names.end() ) {
         p.names.push_back( name );
      }
      p.config_ids.push_back( r.integer( 0 ) );
      p.settings.push_back( report::detail::planner_settings( r.text( 2 ) ) );
      for( const auto& [ k, v ] : p.settings.back() ) {
         planner_parameters.insert( k );
      }
      cat->config_planner[ r.integer( 0 ) ] = it->second;
   } );
   cat->planner_parameters.assign( planner_parameters.begin(), planner_parameters.end() );
   for( std::size_t pi = 0; pi < cat->planners.size(); ++pi ) {
      const auto& p = cat->planners[ pi ];
      for( std::size_t k = 0; k < p.config_ids.size(); ++k ) {
         cat->configs.push_back( catalog::config_row{ p.config_ids[ k ], pi, &p.settings[ k ] } );
      }
   }
   std::sort( cat->configs.begin(), cat->configs.end(), []( const auto& a, const auto& b ) { return a.id < b.id; } );
   for( std::size_t k = 0; k < cat->configs.size(); ++k ) {
      cat->config_index[ cat->configs[ k ].id ] = k;
   }

   // Enums and attributes.
   std::map< std::string, std::map< std::int64_t, std::string > > enums;
   if( !s.columns( "enums" ).empty() ) {
      s.query( "SELECT name, value, description FROM enums", {}, [ & ]( const cursor& r ) { enums[ r.text( 0 ) ][ r.integer( 1 ) ] = r.text( 2 ); } );
   }
   for( const auto& [ name, type ] : s.columns( "runs" ) ) {
      if( name == "id" || name == "experimentid" || name == "plannerid" ) {
         continue;
      }
      attribute_info a;
      a.name = name;
      a.declared_type = type;
      const auto e = enums.find( name );
      a.kind = kind_of_type( type, e != enums.end() );
      if( e != enums.end() ) {
         a.labels = e->second;
      }
      cat->attributes.push_back( std::move( a ) );
   }
   for( const auto& [ name, type ] : s.columns( "progress" ) ) {
      if( name != "runid" && name != "time" ) {
         cat->progress_columns.push_back( name );
      }
   }

   // Problems: name, time limit and memory limit.
   std::map< std::tuple< std::string, std::string, std::string >, std::size_t > problem_index;
   std::map< std::string, std::size_t > per_name;
   for( std::size_t i = 0; i < cat->experiments.size(); ++i ) {
      const auto& e = cat->experiments[ i ];
      const auto key = std::make_tuple( e.name, report::detail::format_exact( e.timelimit ), report::detail::format_exact( e.memorylimit ) );
      auto it = problem_index.find( key );
      if( it == problem_index.end() ) {
         it = problem_index.emplace( key, cat->problems.size() ).first;
         cat->problems.push_back( problem{ e.name, {} } );
         ++per_name[ e.name ];
      }
      cat->problems[ it->second ].experiments.push_back( i );
   }
   for( auto& p : cat->problems ) {
      if( per_name[ p.label ] > 1 ) {
         const auto& e = cat->experiments[ p.experiments.front() ];
         p.label += " (time limit " + report::detail::format_number( e.timelimit ) + " s, memory limit " + report::detail::format_number( e.memorylimit ) + " MB)";
      }
   }
   std::set< std::string > versions;
   for( const auto& e : cat->experiments ) {
      versions.insert( e.version );
   }
   cat->versions.assign( versions.begin(), versions.end() );
   std::sort( cat->versions.begin(), cat->versions.end(), version_less );

   s.query( "SELECT max(id) FROM runs", {}, [ & ]( const cursor& r ) { c->max_run_id = r.null( 0 ) ? 0 : r.integer( 0 ); } );
   c->cat = std::move( cat );
   std::lock_guard< std::mutex > lock( m_state );
   m_caches = c;
   return c;
}

std::shared_ptr< const catalog > store::get_catalog()
{
   return current()->cat;
}

std::shared_ptr< const std::vector< run_block > > store::runs()
{
   auto c = current();
   {
      std::lock_guard< std::mutex > lock( m_state );
      if( c->runs ) {
         return c->runs;
      }
   }
   std::lock_guard< std::mutex > db( m_db );
   {
      std::lock_guard< std::mutex > lock( m_state );
      if( c->runs ) {
         return c->runs;
      }
   }
   const auto& cat = *c->cat;
   std::map< std::int64_t, std::size_t > experiment_index;
   for( std::size_t i = 0; i < cat.experiments.size(); ++i ) {
      experiment_index[ cat.experiments[ i ].id ] = i;
   }
   auto blocks = std::make_shared< std::vector< run_block > >( cat.experiments.size() );
   m_source->query( "SELECT id, experimentid, plannerid FROM runs WHERE id <= " + m_source->placeholder( 1 ) + " ORDER BY id", { c->max_run_id }, [ & ]( const cursor& r ) {
      if( r.null( 1 ) || r.null( 2 ) ) {
         return;
      }
      const auto e = experiment_index.find( r.integer( 1 ) );
      const auto k = cat.config_index.find( r.integer( 2 ) );
      if( e == experiment_index.end() || k == cat.config_index.end() ) {
         return;
      }
      auto& b = ( *blocks )[ e->second ];
      b.ids.push_back( r.integer( 0 ) );
      b.planner.push_back( static_cast< std::uint32_t >( cat.configs[ k->second ].planner ) );
      b.config.push_back( static_cast< std::uint32_t >( k->second ) );
   } );
   std::size_t bytes = 0;
   for( auto& b : *blocks ) {
      b.ids.shrink_to_fit();
      b.planner.shrink_to_fit();
      b.config.shrink_to_fit();
      bytes += b.ids.size() * 16;
   }
   std::lock_guard< std::mutex > lock( m_state );
   c->runs = blocks;
   c->bytes += bytes;
   return blocks;
}

std::shared_ptr< const run_column > store::column( const std::string& attribute )
{
   auto c = current();
   if( c->cat->find_attribute( attribute ) == nullptr ) {
      throw store_error( "no run attribute " + attribute, true );
   }
   auto blocks = runs();
   {
      std::lock_guard< std::mutex > lock( m_state );
      const auto it = c->columns.find( attribute );
      if( it != c->columns.end() ) {
         return it->second;
      }
   }
   std::lock_guard< std::mutex > db( m_db );
   {
      std::lock_guard< std::mutex > lock( m_state );
      const auto it = c->columns.find( attribute );
      if( it != c->columns.end() ) {
         return it->second;
      }
   }
   const auto& cat = *c->cat;
   std::map< std::int64_t, std::size_t > experiment_index;
   for( std::size_t i = 0; i < cat.experiments.size(); ++i ) {
      experiment_index[ cat.experiments[ i ].id ] = i;
   }
   auto col = std::make_shared< run_column >( blocks->size() );
   for( std::size_t i = 0; i < blocks->size(); ++i ) {
      ( *col )[ i ].reserve( ( *blocks )[ i ].ids.size() );
   }
   // The same rows, in the same order, as runs().
   m_source->query( "SELECT experimentid, plannerid, " + quote( attribute ) + " FROM runs WHERE id <= " + m_source->placeholder( 1 ) + " ORDER BY id", { c->max_run_id }, [ & ]( const cursor& r ) {
      if( r.null( 0 ) || r.null( 1 ) ) {
         return;
      }
      const auto e = experiment_index.find( r.integer( 0 ) );
      if( e == experiment_index.end() || cat.config_planner.count( r.integer( 1 ) ) == 0 ) {
         return;
      }
      ( *col )[ e->second ].push_back( usable( r.real( 2 ) ) );
   } );
   for( std::size_t i = 0; i < blocks->size(); ++i ) {
      if( ( *col )[ i ].size() != ( *blocks )[ i ].ids.size() ) {
         throw store_error( "the runs table changed while it was read", false );
      }
   }
   std::lock_guard< std::mutex > lock( m_state );
   c->columns[ attribute ] = col;
   for( const auto& v : *col ) {
      c->bytes += v.size() * sizeof( double );
   }
   return col;
}

std::shared_ptr< const progress_rows > store::progress( std::size_t experiment, const std::string& column )
{
   auto c = current();
   const auto& cat = *c->cat;
   if( std::find( cat.progress_columns.begin(), cat.progress_columns.end(), column ) == cat.progress_columns.end() ) {
      throw store_error( "no progress attribute " + column, true );
   }
   auto blocks = runs();
   const auto key = std::make_pair( experiment, column );
   {
      std::lock_guard< std::mutex > lock( m_state );
      const auto it = c->progress.find( key );
      if( it != c->progress.end() ) {
         return it->second;
      }
   }
   std::lock_guard< std::mutex > db( m_db );
   {
      std::lock_guard< std::mutex > lock( m_state );
      const auto it = c->progress.find( key );
      if( it != c->progress.end() ) {
         return it->second;
      }
   }
   auto rows = std::make_shared< progress_rows >();
   const auto& ids = ( *blocks )[ experiment ].ids;
   // Runs of one log have consecutive ids: a few range scans of progress's primary key.
   std::vector< std::pair< std::int64_t, std::int64_t > > ranges;
   for( const auto id : ids ) {
      if( !ranges.empty() && ranges.back().second + 1 == id ) {
         ranges.back().second = id;
      }
      else {
         ranges.emplace_back( id, id );
      }
   }
   const auto add = [ & ]( const cursor& r ) {
      const auto it = std::lower_bound( ids.begin(), ids.end(), r.integer( 0 ) );
      const double t = r.real( 1 );
      if( it == ids.end() || *it != r.integer( 0 ) || !std::isfinite( t ) ) {
         return;
      }
      rows->run.push_back( static_cast< std::uint32_t >( it - ids.begin() ) );
      rows->time.push_back( t );
      rows->value.push_back( usable( r.real( 2 ) ) );
   };
   const std::string head = "SELECT runid, time, " + quote( column ) + " FROM progress WHERE ";
   if( ranges.size() <= 64 ) {
      for( const auto& [ a, b ] : ranges ) {
         m_source->query( head + "runid BETWEEN " + m_source->placeholder( 1 ) + " AND " + m_source->placeholder( 2 ) + " ORDER BY runid, time", { a, b }, add );
      }
   }
   else {
      m_source->query( head + "runid IN (SELECT id FROM runs WHERE experimentid = " + m_source->placeholder( 1 ) + ") ORDER BY runid, time", { cat.experiments[ experiment ].id }, add );
   }
   std::lock_guard< std::mutex > lock( m_state );
   c->progress[ key ] = rows;
   c->bytes += rows->run.size() * 20;
   return rows;
}

std::shared_ptr< const void > store::memo( const std::string& key, const std::function< std::shared_ptr< const void >() >& make )
{
   auto c = current();
   std::lock_guard< std::mutex > one( m_memo );
   {
      std::lock_guard< std::mutex > lock( m_state );
      const auto it = c->memos.find( key );
      if( it != c->memos.end() ) {
         return it->second;
      }
   }
   auto value = make();
   std::lock_guard< std::mutex > lock( m_state );
   if( c->memos.size() >= 64 ) {
      c->memos.clear();
   }
   c->memos[ key ] = value;
   return value;
}

std::shared_ptr< const void > store::find_answer( const std::string& key )
{
   auto c = current();
   std::lock_guard< std::mutex > lock( m_state );
   const auto it = c->answers.find( key );
   return it == c->answers.end() ? nullptr : it->second;
}

void store::keep_answer( const std::string& key, std::shared_ptr< const void > answer, std::size_t bytes )
{
   constexpr std::size_t budget = 32u << 20;
   auto c = current();
   std::lock_guard< std::mutex > lock( m_state );
   if( bytes > budget / 8 ) {
      return;
   }
   if( c->answer_bytes + bytes > budget ) {
      c->answers.clear();
      c->answer_bytes = 0;
   }
   c->answer_bytes += bytes + key.size();
   c->answers[ key ] = std::move( answer );
}

void store::refresh()
{
   if( !m_source->live() ) {
      return;
   }
   const auto now = now_ms();
   {
      std::lock_guard< std::mutex > lock( m_state );
      if( now - m_last_check_ms < 1000 ) {
         return;
      }
      m_last_check_ms = now;
   }
   std::string fingerprint;
   {
      std::lock_guard< std::mutex > db( m_db );
      m_source->query( "SELECT (SELECT max(id) FROM runs), (SELECT max(id) FROM experiments), (SELECT count(*) FROM experiments), (SELECT max(id) FROM \"plannerConfigs\")", {}, [ & ]( const cursor& r ) {
         for( int i = 0; i < 4; ++i ) {
            fingerprint += r.text( i ) + "/";
         }
      } );
   }
   std::lock_guard< std::mutex > lock( m_state );
   if( fingerprint != m_fingerprint ) {
      if( !m_fingerprint.empty() ) {
         m_caches.reset();
      }
      m_fingerprint = fingerprint;
   }
}

std::size_t store::cache_bytes()
{
   std::lock_guard< std::mutex > lock( m_state );
   return m_caches ? m_caches->bytes : 0;
}

}  // namespace benchlog::serve::detail
