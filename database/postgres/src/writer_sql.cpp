// The tokens of the writer's SQL (writer_sql.hpp).
#include "writer_sql.hpp"

#include "detail.hpp"

namespace benchlog::postgres::detail {

std::vector< token > tokenize( std::string_view sql )
{
   std::vector< token > out;
   std::size_t i = 0;
   while( i < sql.size() ) {
      const char c = sql[ i ];
      if( c == ' ' || c == '\n' || c == '\t' || c == '\r' ) {
         token t;
         t.text = " ";
         while( i < sql.size() && ( sql[ i ] == ' ' || sql[ i ] == '\n' || sql[ i ] == '\t' || sql[ i ] == '\r' ) ) {
            ++i;
         }
         out.push_back( std::move( t ) );
      }
      else if( c == '"' ) {
         token t;
         t.k = token::kind::quoted;
         ++i;
         while( i < sql.size() ) {
            if( sql[ i ] == '"' ) {
               if( i + 1 < sql.size() && sql[ i + 1 ] == '"' ) {
                  t.text += '"';
                  i += 2;
                  continue;
               }
               ++i;
               break;
            }
            t.text += sql[ i++ ];
         }
         out.push_back( std::move( t ) );
      }
      else if( c == '\'' ) {
         token t;
         t.text += sql[ i++ ];
         while( i < sql.size() ) {
            t.text += sql[ i ];
            if( sql[ i++ ] == '\'' ) {
               if( i < sql.size() && sql[ i ] == '\'' ) {
                  t.text += sql[ i++ ];
                  continue;
               }
               break;
            }
         }
         out.push_back( std::move( t ) );
      }
      else if( c == '$' && i + 1 < sql.size() && sql[ i + 1 ] >= '0' && sql[ i + 1 ] <= '9' ) {
         token t;
         t.k = token::kind::param;
         t.text += sql[ i++ ];
         while( i < sql.size() && sql[ i ] >= '0' && sql[ i ] <= '9' ) {
            t.number = t.number * 10 + ( sql[ i ] - '0' );
            t.text += sql[ i++ ];
         }
         out.push_back( std::move( t ) );
      }
      else if( ( c >= 'a' && c <= 'z' ) || ( c >= 'A' && c <= 'Z' ) || c == '_' ) {
         token t;
         t.k = token::kind::word;
         while( i < sql.size() && ( ( sql[ i ] >= 'a' && sql[ i ] <= 'z' ) || ( sql[ i ] >= 'A' && sql[ i ] <= 'Z' ) || ( sql[ i ] >= '0' && sql[ i ] <= '9' ) || sql[ i ] == '_' ) ) {
            t.text += sql[ i++ ];
         }
         out.push_back( std::move( t ) );
      }
      else {
         token t;
         t.text = std::string( 1, c );
         ++i;
         out.push_back( std::move( t ) );
      }
   }
   return out;
}

bool word_is( const token& t, std::string_view w ) noexcept
{
   return t.k == token::kind::word && iequals( t.text, w );
}

std::optional< storage::table > table_of( std::string_view name ) noexcept
{
   for( const auto t : { storage::table::experiments, storage::table::planner_configs, storage::table::enums, storage::table::runs, storage::table::progress, storage::table::logs } ) {
      if( name == storage::table_name( t ) ) {
         return t;
      }
   }
   return std::nullopt;
}

}  // namespace benchlog::postgres::detail
