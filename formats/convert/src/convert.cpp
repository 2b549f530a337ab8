// convert(): the steps of `benchlog convert` and of Python's convert() in one place.
#include "benchlog/convert.hpp"

#include <fstream>
#include <iostream>
#include <memory>

#include "benchlog/document.hpp"
#include "benchlog/json.hpp"
#include "benchlog/validator.hpp"
#include "benchlog/writer.hpp"

namespace benchlog {

namespace {

// The input's format from its first bytes ('{' starts a JSON document).
bool input_is_json( const std::string& input )
{
   if( input == "-" ) {
      return std::cin.peek() == '{';
   }
   std::ifstream in( input, std::ios::binary );
   char head[ 4096 ];
   in.read( head, sizeof( head ) );
   return json::looks_like_json( std::string_view( head, std::size_t( in.gcount() ) ) );
}

std::vector< diagnostic > errors_of( const std::vector< diagnostic >& all )
{
   std::vector< diagnostic > out;
   for( const auto& d : all ) {
      if( d.is_error() ) {
         out.push_back( d );
      }
   }
   return out;
}

}  // namespace

std::optional< convert_format > convert_format_from_string( std::string_view name ) noexcept
{
   if( name == "log" ) {
      return convert_format::log;
   }
   if( name == "json" ) {
      return convert_format::json;
   }
   if( name == "jsonl" ) {
      return convert_format::jsonl;
   }
   if( name == "csv" ) {
      return convert_format::csv;
   }
   return std::nullopt;
}

bool convert_result::ok() const noexcept
{
   return diagnostics.empty() && !output_failed;
}

convert_result convert( const std::string& input, convert_format format, const convert_options& options, const std::function< std::ostream*() >& open_output )
{
   convert_result result;
   const bool from_json = options.from_json ? *options.from_json : input_is_json( input );

   // A whole document in memory: from JSON, or a log written back as a log.
   std::optional< document > doc;
   if( from_json ) {
      json::read_result read = json::read_document_file( input );
      if( !read.ok() ) {
         result.diagnostics = errors_of( read.diagnostics );
         return result;
      }
      doc = std::move( read.doc );
   }
   else if( format == convert_format::log ) {
      read_result read = read_file( input );
      if( !read.report.valid() ) {
         result.diagnostics = errors_of( read.report.diagnostics );
         return result;
      }
      doc = std::move( read.doc );
   }

   std::ostream* out = open_output();
   if( out == nullptr ) {
      result.output_failed = true;
      return result;
   }
   std::unique_ptr< handler > converter;
   csv::writer* csv_writer = nullptr;
   switch( format ) {
      case convert_format::json:
         converter = std::make_unique< json::document_writer >( *out );
         break;
      case convert_format::jsonl:
         converter = std::make_unique< json::lines_writer >( *out, options.nonfinite.value_or( nonfinite_form::null ) );
         break;
      case convert_format::csv: {
         auto w = std::make_unique< csv::writer >( *out, options.table, options.nonfinite.value_or( nonfinite_form::name ) );
         csv_writer = w.get();
         converter = std::move( w );
         break;
      }
      case convert_format::log:
         break;
   }

   if( doc ) {
      if( format == convert_format::log ) {
         write_options w;
         w.keep_layout = !options.normalize;
         write_log( *doc, *out, w );
      }
      else {
         if( csv_writer != nullptr ) {
            csv_writer->plan( { &*doc } );
         }
         replay( *doc, *converter, input );
      }
      return result;
   }
   // A log streamed through the validator and the converter in one pass.
   validator check( input == "-" ? std::string( "<stdin>" ) : input );
   tee_handler both( { &check, converter.get() } );
   const parse_result parsed = parse_file( input, both );
   const validation_report report = check.finish( parsed );
   if( !report.valid() ) {
      result.diagnostics = errors_of( report.diagnostics );
   }
   return result;
}

}  // namespace benchlog
