// The value conventions of the reference and the fixes (value_rules.hpp).
#include "value_rules.hpp"

#include <algorithm>
#include <utility>

#include "benchlog/ascii.hpp"
#include "reference_text.hpp"

namespace benchlog::storage::detail {

namespace {

column_spec run_column( const property_decl& p )
{
   // The reference: type = last word, column = the other words joined by '_'.
   const std::string line = p.type.empty() ? p.name : p.name + " " + p.type;
   const auto tokens = py_split( line );
   if( tokens.size() >= 2 ) {
      return column_spec{ join( tokens, tokens.size() - 1, "_" ), safe_type( tokens.back() ) };
   }
   // One word: the reference cannot read it; keep the word as the column, untyped.
   return column_spec{ tokens.empty() ? p.name : std::string( tokens.front() ), safe_type( "" ) };
}

std::string type_word_of( const property_decl& p )
{
   const std::string line = p.type.empty() ? p.name : p.name + " " + p.type;
   const auto tokens = py_split( line );
   return tokens.size() >= 2 ? std::string( tokens.back() ) : std::string();
}

}  // namespace

rule rule_of( std::string_view type_word )
{
   switch( kind_of_type( type_word ) ) {
      case value_kind::boolean:
         return rule::boolean;
      case value_kind::real:
         return rule::real;
      case value_kind::integer:
      case value_kind::enum_index:
         return rule::integer;
      case value_kind::text:
         return rule::text;
      case value_kind::unknown:
         break;
   }
   const std::string affinity = safe_type( type_word );
   return ( affinity == "INTEGER" || affinity == "REAL" || affinity == "NUMERIC" ) ? rule::numeric : rule::text;
}

value map_value( std::string_view t, rule r, bool empty_is_text )
{
   if( t.empty() && empty_is_text ) {
      return value::text( std::string() );
   }
   const mapped m = map_cell( t, r );
   switch( m.k ) {
      case cell::kind::null:
         return value::null();
      case cell::kind::zero:
         return value::integer( 0 );
      case cell::kind::one:
         return value::integer( 1 );
      case cell::kind::integer:   // bound as text, like the reference (experiment columns are few)
      case cell::kind::text:
         break;
   }
   std::string s( m.text );
   if( m.rewritten ) {
      std::replace( s.begin(), s.end(), ',', '.' );
   }
   return value::text( std::move( s ) );
}

value header_number( const std::string& token )
{
   if( const auto d = parse_double( token ) ) {
      return value::real( *d );
   }
   const typed_value v = interpret( token, value_kind::real );
   if( v.t == typed_value::tag::real ) {
      return value::real( v.r );
   }
   return value::null();
}

void columns_of( const std::vector< property_decl >& properties, std::vector< column_spec >& columns, std::vector< int >& keep, std::vector< rule >& rules )
{
   columns.clear();
   keep.clear();
   rules.clear();
   for( const auto& p : properties ) {
      column_spec c = run_column( p );
      rules.push_back( rule_of( type_word_of( p ) ) );
      int place = -1;
      for( std::size_t i = 0; i < columns.size(); ++i ) {
         if( iequals( columns[ i ].name, c.name ) ) {
            place = int( i );
            break;
         }
      }
      if( place >= 0 ) {
         keep.push_back( -1 );
         continue;
      }
      keep.push_back( int( columns.size() ) );
      columns.push_back( std::move( c ) );
   }
}

}  // namespace benchlog::storage::detail
