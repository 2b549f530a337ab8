// Schema evolution in a merge (schema_evolution.hpp).
#include "schema_evolution.hpp"

#include <algorithm>

#include "benchlog/ascii.hpp"

namespace benchlog::storage::detail {

namespace {

// SQLite's affinity rules (datatype3.html 3.1): BLOB when the type has none of
// INT, CHAR, CLOB, TEXT, REAL, FLOA, DOUB and contains BLOB, or is empty.
bool blob_affinity( std::string_view type )
{
   return safe_type( type ).empty();
}


}  // namespace

void schema_columns::load( backend& db )
{
   for( const table t : { table::experiments, table::runs, table::progress } ) {
      m_columns[ t ] = db.table_columns( t );
   }
}

const column_info* schema_columns::find( table t, std::string_view name ) const
{
   const auto& columns = m_columns.at( t );
   const auto it = std::find_if( columns.begin(), columns.end(), [ & ]( const column_info& c ) { return iequals( c.name, name ); } );
   return it == columns.end() ? nullptr : &*it;
}

void schema_columns::ensure( backend& db, table t, const std::vector< column_spec >& columns, std::vector< bool >& integer_ok, bool& added )
{
   integer_ok.clear();
   for( const auto& c : columns ) {
      const column_info* existing = find( t, c.name );
      if( existing == nullptr ) {
         db.add_column( t, c.name, c.type );
         added = true;
         m_columns[ t ].push_back( column_info{ c.name, c.type } );
         existing = &m_columns[ t ].back();
      }
      integer_ok.push_back( !blob_affinity( existing->declared_type ) );
   }
}

}  // namespace benchlog::storage::detail
