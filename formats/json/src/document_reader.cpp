// A JSON document back into the log model (spec/json.md, "Reading").
// The tree is json_tree, its fields document_fields, a planner planner_reader.
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>

#include "benchlog/json.hpp"
#include "benchlog/validator.hpp"
#include "benchlog/value.hpp"
#include "benchlog/writer.hpp"
#include "document_fields.hpp"
#include "json_tree.hpp"
#include "planner_reader.hpp"

namespace benchlog::json {

namespace {

using namespace detail;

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
   detail::node root;
   std::size_t error_byte = 0;
   std::string error;
   const bool parsed = detail::parse_tree( text, root, error_byte, error );
   if( !parsed ) {
      // nlohmann counts the position from 1 past the offending byte.
      const std::size_t byte = error_byte > 0 ? error_byte - 1 : 0;
      result.diagnostics.push_back( make_error( name, "not a JSON document: " + error, position_at( text, byte ), text ) );
      return result;
   }
   try {
      result.doc = document_of( root );
   }
   catch( const detail::shape_error& e ) {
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
