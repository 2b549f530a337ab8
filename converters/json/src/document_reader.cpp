// A JSON document back into the log model (spec/json.md, "Reading").
// Long because it is one reader, section by section of spec/json.md, each with its own diagnostics.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "benchlog/json.hpp"
#include "benchlog/validator.hpp"
#include "benchlog/value.hpp"
#include "benchlog/writer.hpp"
#include "encode.hpp"

namespace benchlog::json {

namespace {

// A JSON value that keeps the text of its numbers: a double would lose
// "0.10000000000000001" or "1.50" and thereby the byte-exact round trip.
struct node {
   enum class kind : unsigned char { null, boolean, number, string, array, object };
   kind k = kind::null;
   bool b = false;
   std::string text;   // a string, or a number as written
   std::vector< node > items;
   std::vector< std::pair< std::string, node > > members;

   const node* find( std::string_view key ) const
   {
      for( const auto& [ name, value ] : members ) {
         if( name == key ) {
            return &value;
         }
      }
      return nullptr;
   }
};

constexpr std::size_t max_depth = 64;   // the schema nests 6 deep

class dom_builder : public nlohmann::json_sax< nlohmann::json > {
public:
   explicit dom_builder( node& root ) : m_root( root ) {}

   bool null() override { return value( node{} ); }
   bool boolean( bool v ) override
   {
      node n;
      n.k = node::kind::boolean;
      n.b = v;
      return value( std::move( n ) );
   }
   bool number_integer( number_integer_t v ) override { return number( std::to_string( v ) ); }
   bool number_unsigned( number_unsigned_t v ) override { return number( std::to_string( v ) ); }
   bool number_float( number_float_t /*v*/, const string_t& s ) override { return number( s ); }
   bool string( string_t& v ) override
   {
      node n;
      n.k = node::kind::string;
      n.text = std::move( v );
      detail::restore_raw_bytes( n.text );
      return value( std::move( n ) );
   }
   bool binary( binary_t& /*v*/ ) override { return false; }
   bool start_object( std::size_t /*elements*/ ) override { return open( node::kind::object ); }
   bool key( string_t& k ) override
   {
      m_key = std::move( k );
      detail::restore_raw_bytes( m_key );
      return true;
   }
   bool end_object() override { return close(); }
   bool start_array( std::size_t /*elements*/ ) override { return open( node::kind::array ); }
   bool end_array() override { return close(); }
   bool parse_error( std::size_t position, const std::string& /*last_token*/, const nlohmann::detail::exception& ex ) override
   {
      error_byte = position;
      error = ex.what();
      // "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..." -> the part after ": "
      if( const auto at = error.find( ": " ); at != std::string::npos && error.compare( 0, 15, "[json.exception" ) == 0 ) {
         error = error.substr( at + 2 );
      }
      return false;
   }

   std::size_t error_byte = 0;
   std::string error;

private:
   bool number( std::string text )
   {
      node n;
      n.k = node::kind::number;
      n.text = std::move( text );
      return value( std::move( n ) );
   }

   node* place( node&& n )
   {
      if( m_stack.empty() ) {
         m_root = std::move( n );
         return &m_root;
      }
      node& parent = *m_stack.back();
      if( parent.k == node::kind::object ) {
         parent.members.emplace_back( std::move( m_key ), std::move( n ) );
         return &parent.members.back().second;
      }
      parent.items.push_back( std::move( n ) );
      return &parent.items.back();
   }

   bool value( node&& n )
   {
      place( std::move( n ) );
      return true;
   }

   bool open( node::kind k )
   {
      if( m_stack.size() >= max_depth ) {
         error = "the document nests deeper than " + std::to_string( max_depth ) + " levels";
         return false;
      }
      node n;
      n.k = k;
      m_stack.push_back( place( std::move( n ) ) );
      return true;
   }

   bool close()
   {
      m_stack.pop_back();
      return true;
   }

   node& m_root;
   std::vector< node* > m_stack;
   std::string m_key;
};

// A document that does not follow the schema: where and what.
struct shape_error {
   std::string path;
   std::string message;
};

[[noreturn]] void fail( const std::string& path, const std::string& message )
{
   throw shape_error{ path.empty() ? std::string( "/" ) : path, message };
}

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

// A text that becomes (part of) one log line: no line ends inside.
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

// The cell text a JSON value stands for, without any "text" entry.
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

// The cell: the recorded text when it still matches the value (an edited value wins).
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

// A count line: as recorded in "layout", or "<size> <words>".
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

planner planner_of( const node& p, const std::string& path )
{
   expect( p, node::kind::object, path );
   planner out;
   const node* layout = p.find( "layout" );
   if( layout != nullptr ) {
      expect( *layout, node::kind::object, child( path, "layout" ) );
   }
   const std::string layout_path = child( path, "layout" );
   auto& h = out.header;
   h.name.value = line_member( p, "name", path );
   const std::string common_path = child( path, "common_properties" );
   const node& common = expect( member( p, "common_properties", path ), node::kind::array, common_path );
   for( std::size_t k = 0; k < common.items.size(); ++k ) {
      const std::string at = child( common_path, k );
      const node& c = expect( common.items[ k ], node::kind::object, at );
      h.common.push_back( common_property{ line_member( c, "name", at ), line_member( c, "value", at ), {} } );
   }
   h.common_count = count_of( layout, "common_count", h.common.size(), "common properties", layout_path );
   h.properties = properties_of( member( p, "run_properties", path ), child( path, "run_properties" ) );
   h.property_count = count_of( layout, "property_count", h.properties.size(), "properties for each run", layout_path );
   std::vector< value_kind > kinds;
   for( const auto& d : h.properties ) {
      kinds.push_back( kind_of_type( d.type ) );
   }

   const std::vector< std::string > keys = detail::run_keys( h.properties );
   // Texts recorded for single cells: (run, property index) -> text.
   std::map< std::pair< std::size_t, std::size_t >, const node* > texts;
   if( const node* rt = p.find( "run_text" ) ) {
      const std::string at = child( path, "run_text" );
      expect( *rt, node::kind::array, at );
      for( std::size_t k = 0; k < rt->items.size(); ++k ) {
         const std::string e = child( at, k );
         const node& entry = expect( rt->items[ k ], node::kind::array, e );
         if( entry.items.size() != 3 ) {
            fail( e, "expected [run, property index, text]" );
         }
         texts[ { index_of( entry.items[ 0 ], child( e, 0 ) ), index_of( entry.items[ 1 ], child( e, 1 ) ) } ] = &entry.items[ 2 ];
      }
   }

   const std::string runs_path = child( path, "runs" );
   const node& runs = expect( member( p, "runs", path ), node::kind::array, runs_path );
   out.runs.reserve( runs.items.size() );
   for( std::size_t r = 0; r < runs.items.size(); ++r ) {
      const std::string at = child( runs_path, r );
      const node& row = expect( runs.items[ r ], node::kind::object, at );
      run cells;
      cells.values.resize( h.properties.size() );
      std::size_t matched = 0;
      for( std::size_t k = 0; k < h.properties.size(); ++k ) {
         const auto& name = keys[ k ];
         // Rows are written in property order: try the same position first.
         const node* v = nullptr;
         if( k < row.members.size() && row.members[ k ].first == name ) {
            v = &row.members[ k ].second;
         }
         else {
            v = row.find( name );
         }
         if( v == nullptr ) {
            continue;   // an absent member is a missing value
         }
         ++matched;
         const auto t = texts.empty() ? texts.end() : texts.find( { r, k } );
         cells.values[ k ] = cell_text( *v, t == texts.end() ? nullptr : t->second, kinds[ k ], child( at, name ) );
         check_cell( cells.values[ k ], child( at, name ) );
      }
      if( matched != row.members.size() ) {
         for( const auto& [ name, value ] : row.members ) {
            const bool declared = std::find( keys.begin(), keys.end(), name ) != keys.end();
            if( !declared ) {
               fail( child( at, name ), "not a run property of this planner" );
            }
         }
         fail( at, "a property appears twice" );
      }
      out.runs.push_back( std::move( cells ) );
   }
   h.run_count = count_of( layout, "run_count", out.runs.size(), "runs", layout_path );
   if( layout != nullptr ) {
      if( const node* rows = layout->find( "rows_without_separator" ) ) {
         const std::string at = child( layout_path, "rows_without_separator" );
         expect( *rows, node::kind::array, at );
         for( std::size_t k = 0; k < rows->items.size(); ++k ) {
            const std::size_t r = index_of( rows->items[ k ], child( at, k ) );
            if( r >= out.runs.size() ) {
               fail( child( at, k ), "no such run" );
            }
            out.runs[ r ].trailing_separator = false;
         }
      }
   }

   if( const node* progress = p.find( "progress" ); progress != nullptr && progress->k != node::kind::null ) {
      const std::string at = child( path, "progress" );
      expect( *progress, node::kind::object, at );
      const node* playout = progress->find( "layout" );
      if( playout != nullptr ) {
         expect( *playout, node::kind::object, child( at, "layout" ) );
      }
      progress_block block;
      block.header.properties = properties_of( member( *progress, "properties", at ), child( at, "properties" ) );
      block.header.property_count = count_of( playout, "property_count", block.header.properties.size(), "progress properties for each run", child( at, "layout" ) );
      std::vector< value_kind > pkinds;
      for( const auto& d : block.header.properties ) {
         pkinds.push_back( kind_of_type( d.type ) );
      }
      std::map< std::tuple< std::size_t, std::size_t, std::size_t >, const node* > ptexts;
      if( const node* pt = progress->find( "text" ) ) {
         const std::string tp = child( at, "text" );
         expect( *pt, node::kind::array, tp );
         for( std::size_t k = 0; k < pt->items.size(); ++k ) {
            const std::string e = child( tp, k );
            const node& entry = expect( pt->items[ k ], node::kind::array, e );
            if( entry.items.size() != 4 ) {
               fail( e, "expected [run, sample, value, text]" );
            }
            ptexts[ { index_of( entry.items[ 0 ], child( e, 0 ) ), index_of( entry.items[ 1 ], child( e, 1 ) ), index_of( entry.items[ 2 ], child( e, 2 ) ) } ] = &entry.items[ 3 ];
         }
      }
      const std::string rp = child( at, "runs" );
      const node& pruns = expect( member( *progress, "runs", at ), node::kind::array, rp );
      for( std::size_t r = 0; r < pruns.items.size(); ++r ) {
         const std::string rpath = child( rp, r );
         const node& samples = expect( pruns.items[ r ], node::kind::array, rpath );
         progress_run pr;
         for( std::size_t s = 0; s < samples.items.size(); ++s ) {
            const std::string spath = child( rpath, s );
            const node& sample = expect( samples.items[ s ], node::kind::array, spath );
            progress_sample values;
            for( std::size_t v = 0; v < sample.items.size(); ++v ) {
               const auto t = ptexts.empty() ? ptexts.end() : ptexts.find( { r, s, v } );
               values.push_back( cell_text( sample.items[ v ], t == ptexts.end() ? nullptr : t->second, v < pkinds.size() ? pkinds[ v ] : value_kind::unknown, child( spath, v ) ) );
               check_progress_value( values.back(), child( spath, v ) );
            }
            pr.samples.push_back( std::move( values ) );
         }
         block.runs.push_back( std::move( pr ) );
      }
      block.header.run_count = count_of( playout, "run_count", block.runs.size(), "runs", child( at, "layout" ) );
      out.progress = std::move( block );
   }
   return out;
}

document document_of( const node& root )
{
   const std::string path;
   expect( root, node::kind::object, path );
   if( line_member( root, "format", path ) != "benchlog" ) {
      fail( "/format", "expected \"benchlog\"" );
   }
   const node& version_node = member( root, "format_version", path );
   if( version_node.k != node::kind::number || version_node.text != std::to_string( format_version ) ) {
      fail( "/format_version", "this benchlog reads format_version " + std::to_string( format_version ) );
   }
   document doc;
   auto& pre = doc.pre;
   if( const auto d = optional_line( root, "dialect", path ) ) {
      doc.detected = dialect_from_string( *d ).value_or( dialect::unknown );
   }
   const node* layout = root.find( "layout" );
   if( layout != nullptr ) {
      expect( *layout, node::kind::object, "/layout" );
   }
   if( auto library = optional_line( root, "library", path ) ) {
      pre.library = text_line{ std::move( *library ), {} };
      if( auto version = optional_line( root, "version", path ) ) {
         pre.version = text_line{ std::move( *version ), {} };
      }
   }
   if( const node* metadata = root.find( "metadata" ) ) {
      expect( *metadata, node::kind::array, "/metadata" );
      for( std::size_t k = 0; k < metadata->items.size(); ++k ) {
         pre.metadata.push_back( metadata_line{ line_string( metadata->items[ k ], child( "/metadata", k ) ), {} } );
      }
   }
   pre.experiment.value = line_member( root, "experiment", path );
   if( const node* props = root.find( "experiment_properties" ); props != nullptr && props->k != node::kind::null ) {
      expect( *props, node::kind::array, "/experiment_properties" );
      for( std::size_t k = 0; k < props->items.size(); ++k ) {
         const std::string at = child( "/experiment_properties", k );
         const node& p = expect( props->items[ k ], node::kind::object, at );
         experiment_property e;
         e.name = line_member( p, "name", at );
         if( auto type = optional_line( p, "type", at ) ) {
            e.type = std::move( *type );
         }
         e.value = cell_text( member( p, "value", at ), p.find( "text" ), kind_of_type( e.type ), child( at, "value" ) );
         if( e.value.find_first_of( "\r\n" ) != std::string::npos ) {
            fail( child( at, "value" ), "a line break inside a one-line value" );
         }
         pre.experiment_properties.push_back( std::move( e ) );
      }
      pre.experiment_property_count = count_of( layout, "experiment_property_count", pre.experiment_properties.size(), "experiment properties", "/layout" );
   }
   pre.hostname.value = line_member( root, "hostname", path );
   pre.date.value = line_member( root, "date", path );
   if( auto goal = optional_line( root, "goal_name", path ) ) {
      pre.goal_name = text_line{ std::move( *goal ), {} };
   }
   if( auto start = optional_line( root, "start_name", path ) ) {
      pre.start_name = text_line{ std::move( *start ), {} };
   }
   pre.setup = block_of( root, "setup", path );
   pre.cpuinfo = block_of( root, "cpuinfo", path );
   if( pre.cpuinfo && !pre.setup ) {
      fail( "/cpuinfo", "a cpuinfo block needs a setup block before it" );
   }
   const node* texts = root.find( "text" );
   if( texts != nullptr ) {
      expect( *texts, node::kind::object, "/text" );
   }
   if( const node* seed = root.find( "seed" ); seed != nullptr && seed->k != node::kind::null ) {
      pre.seed = text_line{ value_text( *seed, value_kind::text, "/seed" ), {} };
      if( pre.seed->value.empty() || pre.seed->value.find_first_of( " \r\n" ) != std::string::npos ) {
         fail( "/seed", "expected a value without spaces" );
      }
   }
   pre.time_limit = typed_line( root, texts, "time_limit", value_kind::real, path );
   pre.memory_limit = optional_typed_line( root, texts, "memory_limit", value_kind::real, path );
   pre.run_count = optional_typed_line( root, texts, "run_count", value_kind::integer, path );
   pre.total_time = typed_line( root, texts, "total_time", value_kind::real, path );
   if( const node* enums = root.find( "enums" ); enums != nullptr && enums->k != node::kind::null ) {
      expect( *enums, node::kind::array, "/enums" );
      for( std::size_t k = 0; k < enums->items.size(); ++k ) {
         const std::string at = child( "/enums", k );
         const node& e = expect( enums->items[ k ], node::kind::object, at );
         enum_decl d;
         d.name = line_member( e, "name", at );
         const node& values = expect( member( e, "values", at ), node::kind::array, child( at, "values" ) );
         for( std::size_t v = 0; v < values.items.size(); ++v ) {
            d.values.push_back( line_string( values.items[ v ], child( child( at, "values" ), v ) ) );
            if( d.values.back().find( '|' ) != std::string::npos ) {
               fail( child( child( at, "values" ), v ), "an enum value must not contain '|'" );
            }
         }
         if( d.name.find( '|' ) != std::string::npos ) {
            fail( child( at, "name" ), "an enum name must not contain '|'" );
         }
         pre.enums.push_back( std::move( d ) );
      }
      std::size_t n = pre.enums.size();
      pre.enum_count = count_of( layout, "enum_count", n, n == 1 ? "enum type" : "enum types", "/layout" );
   }
   const node& planners = expect( member( root, "planners", path ), node::kind::array, "/planners" );
   for( std::size_t k = 0; k < planners.items.size(); ++k ) {
      doc.planners.push_back( planner_of( planners.items[ k ], child( "/planners", k ) ) );
   }
   pre.planner_count = count_of( layout, "planner_count", doc.planners.size(), "planners", "/layout" );
   if( layout != nullptr ) {
      if( const node* crlf = layout->find( "crlf" ) ) {
         doc.lines.crlf = expect( *crlf, node::kind::boolean, "/layout/crlf" ).b;
      }
      if( const node* cr = layout->find( "cr" ) ) {
         doc.lines.cr = expect( *cr, node::kind::boolean, "/layout/cr" ).b;
      }
      if( const node* final_newline = layout->find( "final_newline" ) ) {
         doc.lines.final_newline = expect( *final_newline, node::kind::boolean, "/layout/final_newline" ).b;
      }
   }
   return doc;
}

diagnostic make_error( const std::string& name, std::string message, position pos, std::string_view text )
{
   diagnostic d;
   d.level = severity::error;
   d.id = code::io_error;
   d.message = std::move( message );
   d.file = name;
   d.pos = pos;
   if( pos.line > 0 ) {
      d.source_line = std::string( line_at( text, pos.byte ) );
   }
   return d;
}

position position_at( std::string_view text, std::size_t byte )
{
   byte = std::min( byte, text.size() );
   position p;
   p.byte = byte;
   p.line = 1;
   std::size_t line_start = 0;
   for( std::size_t i = 0; i < byte; ++i ) {
      if( text[ i ] == '\n' ) {
         ++p.line;
         line_start = i + 1;
      }
   }
   p.column = byte - line_start + 1;
   return p;
}

}  // namespace

read_result read_document( std::string_view text, const std::string& name )
{
   read_result result;
   node root;
   dom_builder builder( root );
   const bool parsed = nlohmann::json::sax_parse( text.begin(), text.end(), &builder );
   if( !parsed ) {
      // nlohmann counts the position from 1 past the offending byte.
      const std::size_t byte = builder.error_byte > 0 ? builder.error_byte - 1 : 0;
      result.diagnostics.push_back( make_error( name, "not a JSON document: " + builder.error, position_at( text, byte ), text ) );
      return result;
   }
   try {
      result.doc = document_of( root );
   }
   catch( const shape_error& e ) {
      result.diagnostics.push_back( make_error( name, "not a benchlog document at " + e.path + ": " + e.message, {}, {} ) );
      return result;
   }
   // What the document says must also be a valid log: check the log it gives.
   const std::string log = to_log_string( result.doc );
   validate_options options;
   options.force_dialect = result.doc.detected == dialect::unknown ? std::nullopt : std::optional< dialect >( result.doc.detected );
   const validation_report report = validate_string( log, name + " (as a log)", options );
   for( const auto& d : report.diagnostics ) {
      if( d.is_error() ) {
         result.diagnostics.push_back( d );
      }
   }
   return result;
}

read_result read_document_file( const std::string& path )
{
   std::string text;
   if( path == "-" ) {
      text.assign( std::istreambuf_iterator< char >( std::cin ), std::istreambuf_iterator< char >() );
   }
   else {
      std::ifstream in( path, std::ios::binary );
      if( !in ) {
         read_result r;
         r.diagnostics.push_back( make_error( path, std::string( "cannot open: " ) + std::strerror( errno ), {}, {} ) );
         return r;
      }
      text.assign( std::istreambuf_iterator< char >( in ), std::istreambuf_iterator< char >() );
      if( in.bad() ) {
         read_result r;
         r.diagnostics.push_back( make_error( path, "cannot read", {}, {} ) );
         return r;
      }
   }
   return read_document( text, path == "-" ? std::string( "<stdin>" ) : path );
}

bool looks_like_json( std::string_view head ) noexcept
{
   if( head.size() >= 3 && head.compare( 0, 3, "\xEF\xBB\xBF" ) == 0 ) {
      head.remove_prefix( 3 );
   }
   for( char c : head ) {
      if( c == ' ' || c == '\t' || c == '\r' || c == '\n' ) {
         continue;
      }
      return c == '{';
   }
   return false;
}

}  // namespace benchlog::json
