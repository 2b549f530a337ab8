// The fields of a benchlog JSON document (document_fields.hpp).
#include "document_fields.hpp"

#include <cmath>

namespace benchlog::json::detail {

namespace {

const char* kind_name( node::kind k )
{
   switch( k ) {
      case node::kind::null:
         return "null";
      case node::kind::boolean:
         return "a boolean";
      case node::kind::number:
         return "a number";
      case node::kind::string:
         return "a string";
      case node::kind::array:
         return "an array";
      case node::kind::object:
         return "an object";
   }
   return "a value";
}

bool same_value( const std::string& a, const std::string& b, value_kind kind )
{
   if( a == b ) {
      return true;
   }
   // 1e999 reads as a real infinity, "inf" as the infinity tag: one value.
   const auto normal = []( typed_value v ) {
      if( v.t == typed_value::tag::real && !std::isfinite( v.r ) ) {
         v.t = std::isnan( v.r ) ? typed_value::tag::nan : v.r > 0 ? typed_value::tag::pos_inf : typed_value::tag::neg_inf;
      }
      return v;
   };
   const typed_value x = normal( interpret( a, kind ) );
   const typed_value y = normal( interpret( b, kind ) );
   if( x.t != y.t ) {
      // "5" read as an integer and "5.0" as a real are still one number.
      if( ( x.t == typed_value::tag::integer || x.t == typed_value::tag::real ) && ( y.t == typed_value::tag::integer || y.t == typed_value::tag::real ) ) {
         const double dx = x.t == typed_value::tag::integer ? double( x.i ) : x.r;
         const double dy = y.t == typed_value::tag::integer ? double( y.i ) : y.r;
         return dx == dy;
      }
      return false;
   }
   switch( x.t ) {
      case typed_value::tag::boolean:
         return x.b == y.b;
      case typed_value::tag::integer:
         return x.i == y.i;
      case typed_value::tag::real:
         return x.r == y.r || ( std::isnan( x.r ) && std::isnan( y.r ) );
      case typed_value::tag::nan:
      case typed_value::tag::pos_inf:
      case typed_value::tag::neg_inf:
      case typed_value::tag::missing:
         return true;
      case typed_value::tag::text:
      case typed_value::tag::invalid:
         return false;
   }
   return false;
}

}  // namespace

[[noreturn]] void fail( const std::string& path, const std::string& message )
{
   throw shape_error{ path.empty() ? std::string( "/" ) : path, message };
}

std::string child( const std::string& path, std::string_view key )
{
   std::string out = path + '/';
   for( char c : key ) {   // JSON Pointer escapes
      if( c == '~' ) {
         out += "~0";
      }
      else if( c == '/' ) {
         out += "~1";
      }
      else {
         out += c;
      }
   }
   return out;
}

std::string child( const std::string& path, std::size_t index )
{
   return path + '/' + std::to_string( index );
}

const node& expect( const node& n, node::kind k, const std::string& path )
{
   if( n.k != k ) {
      fail( path, std::string( "expected " ) + kind_name( k ) + ", found " + kind_name( n.k ) );
   }
   return n;
}

const node& member( const node& object, std::string_view key, const std::string& path )
{
   const node* n = object.find( key );
   if( n == nullptr ) {
      fail( path, "missing member \"" + std::string( key ) + "\"" );
   }
   return *n;
}

std::string line_string( const node& n, const std::string& path )
{
   expect( n, node::kind::string, path );
   if( n.text.find_first_of( "\r\n" ) != std::string::npos ) {
      fail( path, "a line break inside a one-line value" );
   }
   return n.text;
}

std::string line_member( const node& object, std::string_view key, const std::string& path )
{
   return line_string( member( object, key, path ), child( path, key ) );
}

std::optional< std::string > optional_line( const node& object, std::string_view key, const std::string& path )
{
   const node* n = object.find( key );
   if( n == nullptr || n->k == node::kind::null ) {
      return std::nullopt;
   }
   return line_string( *n, child( path, key ) );
}

std::size_t index_of( const node& n, const std::string& path )
{
   expect( n, node::kind::number, path );
   const auto v = parse_uint64( n.text );
   if( !v ) {
      fail( path, "expected an index, found " + n.text );
   }
   return std::size_t( *v );
}

std::string value_text( const node& v, value_kind kind, const std::string& path )
{
   switch( v.k ) {
      case node::kind::null:
         return std::string();
      case node::kind::boolean:
         return v.b ? "1" : "0";
      case node::kind::number:
      case node::kind::string:
         return v.text;
      case node::kind::array:
      case node::kind::object:
         break;
   }
   (void)kind;
   fail( path, std::string( "expected a number, boolean, string or null, found " ) + kind_name( v.k ) );
}

std::string cell_text( const node& v, const node* text, value_kind kind, const std::string& path )
{
   std::string from_value = value_text( v, kind, path );
   if( text == nullptr ) {
      return from_value;
   }
   expect( *text, node::kind::string, path + " (text)" );
   if( same_value( text->text, from_value, kind ) ) {
      return text->text;
   }
   return from_value;
}

void check_cell( const std::string& cell, const std::string& path )
{
   if( cell.find_first_of( "\r\n" ) != std::string::npos || cell.find( "; " ) != std::string::npos ) {
      fail( path, "a run value must not contain a line break or \"; \"" );
   }
}

void check_progress_value( const std::string& cell, const std::string& path )
{
   if( cell.find_first_of( "\r\n,;" ) != std::string::npos ) {
      fail( path, "a progress value must not contain a line break, ',' or ';'" );
   }
}

count_line count_of( const node* layout, std::string_view key, std::size_t size, std::string_view words, const std::string& path )
{
   if( layout != nullptr ) {
      if( const node* n = layout->find( key ); n != nullptr && n->k != node::kind::null ) {
         const std::string line = line_string( *n, child( path, key ) );
         const std::size_t space = line.find( ' ' );
         return count_line{ line.substr( 0, space ), space == std::string::npos ? std::string() : line.substr( space + 1 ), {} };
      }
   }
   return count_line{ std::to_string( size ), std::string( words ), {} };
}

std::vector< property_decl > properties_of( const node& list, const std::string& path )
{
   expect( list, node::kind::array, path );
   std::vector< property_decl > out;
   for( std::size_t k = 0; k < list.items.size(); ++k ) {
      const std::string at = child( path, k );
      const node& p = expect( list.items[ k ], node::kind::object, at );
      property_decl d;
      d.name = line_member( p, "name", at );
      if( auto type = optional_line( p, "type", at ) ) {
         d.type = std::move( *type );
      }
      if( d.name.find_first_of( ";," ) != std::string::npos ) {
         fail( child( at, "name" ), "a property name must not contain ';' or ','" );
      }
      out.push_back( std::move( d ) );
   }
   return out;
}

std::optional< multi_line_block > block_of( const node& object, std::string_view key, const std::string& path )
{
   const node* n = object.find( key );
   if( n == nullptr || n->k == node::kind::null ) {
      return std::nullopt;
   }
   expect( *n, node::kind::string, child( path, key ) );
   return multi_line_block{ n->text, {} };
}

text_line typed_line( const node& root, const node* texts, std::string_view key, value_kind kind, const std::string& path )
{
   const node& v = member( root, key, path );
   const std::string text = cell_text( v, texts != nullptr ? texts->find( key ) : nullptr, kind, child( path, key ) );
   if( text.find_first_of( " \r\n" ) != std::string::npos || text.empty() ) {
      fail( child( path, key ), "expected a value without spaces" );
   }
   return text_line{ text, {} };
}

std::optional< text_line > optional_typed_line( const node& root, const node* texts, std::string_view key, value_kind kind, const std::string& path )
{
   const node* n = root.find( key );
   if( n == nullptr || n->k == node::kind::null ) {
      return std::nullopt;
   }
   return typed_line( root, texts, key, kind, path );
}

}  // namespace benchlog::json::detail
