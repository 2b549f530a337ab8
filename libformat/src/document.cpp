#include "benchlog/document.hpp"

#include <istream>

namespace benchlog {

void document_builder::on_preamble( const preamble& pre, dialect detected )
{
   m_doc.pre = pre;
   m_doc.detected = detected;
}

void document_builder::on_planner_begin( const planner_header& header )
{
   m_doc.planners.emplace_back();
   m_doc.planners.back().header = header;
}

void document_builder::on_run( const run_view& row )
{
   run r;
   r.values.assign( row.cells->begin(), row.cells->end() );
   r.trailing_separator = row.trailing_separator;
   r.pos = row.pos;
   m_doc.planners.back().runs.push_back( std::move( r ) );
}

void document_builder::on_progress_begin( const progress_header& header )
{
   m_doc.planners.back().progress = progress_block{ header, {} };
}

void document_builder::on_progress_run( const progress_run_view& row )
{
   progress_run r;
   r.pos = row.pos;
   for( const auto& sample : *row.samples ) {
      r.samples.emplace_back( sample.begin(), sample.end() );
   }
   m_doc.planners.back().progress->runs.push_back( std::move( r ) );
}

void document_builder::on_planner_end( const position& dot )
{
   m_doc.planners.back().end_pos = dot;
}

void document_builder::on_end( const layout& lines )
{
   m_doc.lines = lines;
}

namespace {

template< typename Parse >
read_result read_with( const std::string& name, const validate_options& options, Parse&& parse )
{
   read_result result;
   document_builder builder;
   validator check( name, options );
   tee_handler both( { &builder, &check } );
   parse_options po;
   po.force_dialect = options.force_dialect;
   po.max = options.max;
   const parse_result parsed = parse( both, po );
   result.report = check.finish( parsed );
   result.parsed = parsed.ok;
   result.doc = std::move( builder.result() );
   result.doc.detected = parsed.detected;
   return result;
}

}  // namespace

read_result read_file( const std::string& path, const validate_options& options )
{
   return read_with( path == "-" ? std::string( "<stdin>" ) : path, options, [ & ]( handler& h, const parse_options& po ) { return parse_file( path, h, po ); } );
}

read_result read_stream( std::istream& in, const std::string& name, const validate_options& options )
{
   return read_with( name, options, [ & ]( handler& h, const parse_options& po ) { return parse_stream( in, name, h, po ); } );
}

read_result read_string( std::string_view text, const std::string& name, const validate_options& options )
{
   return read_with( name, options, [ & ]( handler& h, const parse_options& po ) { return parse_string( text, name, h, po ); } );
}

}  // namespace benchlog
