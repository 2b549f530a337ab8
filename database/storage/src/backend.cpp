// What every back end shares: names, quoting, declared types, find_or_insert.
#include <string>

#include "benchlog/storage.hpp"
#include "benchlog/value.hpp"

namespace benchlog::storage {

namespace {

bool contains_ignore_case( std::string_view text, std::string_view word ) noexcept
{
   if( word.size() > text.size() ) {
      return false;
   }
   for( std::size_t i = 0; i + word.size() <= text.size(); ++i ) {
      std::size_t k = 0;
      while( k < word.size() ) {
         char c = text[ i + k ];
         c = ( c >= 'a' && c <= 'z' ) ? char( c - 32 ) : c;
         if( c != word[ k ] ) {
            break;
         }
         ++k;
      }
      if( k == word.size() ) {
         return true;
      }
   }
   return false;
}

}  // namespace

const char* table_name( table t ) noexcept
{
   switch( t ) {
      case table::experiments:
         return "experiments";
      case table::planner_configs:
         return "plannerConfigs";
      case table::enums:
         return "enums";
      case table::runs:
         return "runs";
      case table::progress:
         return "progress";
      case table::logs:
         return "benchlog_logs";
   }
   return "";
}

std::string quote_identifier( std::string_view name )
{
   std::string out;
   out.reserve( name.size() + 2 );
   out += '"';
   for( char c : name ) {
      out += c;
      if( c == '"' ) {
         out += '"';
      }
   }
   out += '"';
   return out;
}

std::string safe_type( std::string_view word )
{
   if( kind_of_type( word ) != value_kind::unknown ) {
      return std::string( word );
   }
   // SQLite's affinity rules (datatype3.html, 3.1), in their order.
   if( contains_ignore_case( word, "INT" ) ) {
      return "INTEGER";
   }
   if( contains_ignore_case( word, "CHAR" ) || contains_ignore_case( word, "CLOB" ) || contains_ignore_case( word, "TEXT" ) ) {
      return "TEXT";
   }
   if( word.empty() || contains_ignore_case( word, "BLOB" ) ) {
      return "";
   }
   if( contains_ignore_case( word, "REAL" ) || contains_ignore_case( word, "FLOA" ) || contains_ignore_case( word, "DOUB" ) ) {
      return "REAL";
   }
   return "NUMERIC";
}

void statement::bind_values( int first, const bound_value* values, std::size_t count )
{
   for( std::size_t k = 0; k < count; ++k ) {
      const bound_value& v = values[ k ];
      const int index = first + int( k );
      switch( v.k ) {
         case bound_value::kind::null:
            bind_null( index );
            break;
         case bound_value::kind::integer:
            bind_int( index, v.i );
            break;
         case bound_value::kind::real:
            bind_double( index, v.r );
            break;
         case bound_value::kind::text:
            bind_text( index, v.s );
            break;
      }
   }
}

std::int64_t backend::find_or_insert( table t, const std::vector< std::string >& key_columns, const std::vector< std::string >& key )
{
   const std::string name = quote_identifier( table_name( t ) );
   std::string where;
   std::string columns = "\"id\"";
   std::string values = placeholder( 1 );
   for( std::size_t i = 0; i < key_columns.size(); ++i ) {
      where += ( i == 0 ? "" : " AND " ) + quote_identifier( key_columns[ i ] ) + " = " + placeholder( int( i + 1 ) );
      columns += ", " + quote_identifier( key_columns[ i ] );
      values += ", " + placeholder( int( i + 2 ) );
   }
   auto find = prepare( "SELECT \"id\" FROM " + name + " WHERE " + where );
   for( std::size_t i = 0; i < key.size(); ++i ) {
      find->bind_text( int( i + 1 ), key[ i ] );
   }
   if( find->step() ) {
      return find->column_int( 0 );
   }
   const std::int64_t id = next_id( t );
   auto insert = prepare( "INSERT INTO " + name + " (" + columns + ") VALUES (" + values + ")" );
   insert->bind_int( 1, id );
   for( std::size_t i = 0; i < key.size(); ++i ) {
      insert->bind_text( int( i + 2 ), key[ i ] );
   }
   insert->step();
   return id;
}

}  // namespace benchlog::storage
