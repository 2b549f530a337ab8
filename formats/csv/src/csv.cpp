// Tables of a log as CSV (spec/csv.md).
#include "benchlog/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <ostream>
#include <sstream>
#include <unordered_map>

#include "benchlog/detail/number_text.hpp"
#include "benchlog/detail/output_buffer.hpp"
#include "benchlog/detail/row_cuts.hpp"
#include "benchlog/detail/row_scan.hpp"
#include "benchlog/value.hpp"

namespace benchlog::csv {

using benchlog::detail::output_buffer;

const char* to_string( table t ) noexcept
{
   switch( t ) {
      case table::runs:
         return "runs";
      case table::progress:
         return "progress";
      case table::experiments:
         return "experiments";
      case table::planners:
         return "planners";
   }
   return "runs";
}

std::optional< table > table_from_string( std::string_view name ) noexcept
{
   for( table t : { table::runs, table::progress, table::experiments, table::planners } ) {
      if( name == to_string( t ) ) {
         return t;
      }
   }
   return std::nullopt;
}

namespace {

bool needs_quotes( std::string_view s ) noexcept
{
   for( char c : s ) {
      if( c == ',' || c == '"' || c == '\n' || c == '\r' ) {
         return true;
      }
   }
   return false;
}

void write_text( output_buffer& out, std::string_view s )
{
   if( !needs_quotes( s ) ) {
      out.put( s );
      return;
   }
   out.put( '"' );
   std::size_t from = 0;
   for( std::size_t q = s.find( '"' ); q != std::string_view::npos; q = s.find( '"', q + 1 ) ) {
      out.put( s.substr( from, q + 1 - from ) );
      out.put( '"' );
      from = q + 1;
   }
   out.put( s.substr( from ) );
   out.put( '"' );
}

// NaN and +-infinity as spec/csv.md says: "name" gives NaN (polars reads "nan"
// as text), inf, -inf; "overflow" gives 1e999 for DuckDB, whose sniffer takes a
// column that starts with inf for a date; "null" an empty field.
void write_nonfinite( output_buffer& out, typed_value::tag t, nonfinite_form form )
{
   const bool nan = t == typed_value::tag::nan;
   const bool negative = t == typed_value::tag::neg_inf;
   switch( form ) {
      case nonfinite_form::name:
         out.put( nan ? "NaN" : negative ? "-inf" : "inf" );
         return;
      case nonfinite_form::overflow:
         out.put( nan ? "NaN" : negative ? "-1e999" : "1e999" );
         return;
      case nonfinite_form::null:
         return;
   }
}

// A REAL written as digits only (a time limit of "10") makes every reader type
// the column as integers: ".0" keeps it a float column, the same double.
void write_real( output_buffer& out, std::string_view text )
{
   out.put( text );
   if( is_integer_text( text ) ) {
      out.put( ".0" );
   }
}

bool is_nonfinite( typed_value::tag t ) noexcept
{
   return t == typed_value::tag::nan || t == typed_value::tag::pos_inf || t == typed_value::tag::neg_inf;
}

// A field: numbers in a form every CSV reader parses to the same double as the
// log's text, booleans 0/1, texts quoted when they must be (spec/csv.md).
void write_field( output_buffer& out, std::string_view text, value_kind kind, nonfinite_form form )
{
   if( text.empty() ) {
      return;
   }
   switch( kind ) {
      case value_kind::text:
      case value_kind::unknown:
         write_text( out, text );
         return;
      case value_kind::boolean:
         if( text == "0" || text == "1" ) {
            out.put( text );
         }
         else if( text == "true" || text == "false" ) {
            out.put( text == "true" ? '1' : '0' );
         }
         else {
            write_text( out, text );
         }
         return;
      case value_kind::integer:
      case value_kind::enum_index:
      case value_kind::real: {
         const auto shape = benchlog::detail::shape_of( text );
         // 1e999 overflows: pandas then takes the column for text, so it is written as infinity.
         const bool fits = !benchlog::detail::may_overflow( shape ) || std::isfinite( parse_double( text ).value_or( HUGE_VAL ) );
         if( shape.json && fits && ( kind == value_kind::real || shape.integer ) && text != "-0" ) {
            // already a plain decimal
            if( kind == value_kind::real ) {
               write_real( out, text );
            }
            else {
               out.put( text );
            }
            return;
         }
         const typed_value v = interpret( text, kind );
         if( is_nonfinite( v.t ) ) {
            write_nonfinite( out, v.t, form );
         }
         else if( v.t == typed_value::tag::integer ) {
            out.put( std::to_string( v.i ) );
         }
         else if( v.t == typed_value::tag::real && std::isinf( v.r ) ) {
            write_nonfinite( out, v.r > 0 ? typed_value::tag::pos_inf : typed_value::tag::neg_inf, form );
         }
         else if( v.t == typed_value::tag::real ) {
            char buffer[ 32 ];
            write_real( out, format_shortest( v.r, buffer ) );
         }
         else {
            write_text( out, text );
         }
         return;
      }
   }
}

// The fixed columns of experiments.csv after id (benchlog/reference_schema.hpp).
const std::vector< const char* > fixed_experiment_columns = reference_schema::column_names( reference_schema::experiments, 1 );

// Collects the planner headers through the parser: the fallback of scan_planners.
class header_collector : public handler {
public:
   void on_planner_begin( const planner_header& header ) override
   {
      planner_columns c;
      for( const auto& p : header.properties ) {
         c.run_properties.push_back( p.name );
      }
      for( const auto& p : header.common ) {
         c.common_properties.push_back( p.name );
      }
      result.push_back( std::move( c ) );
   }
   void on_progress_begin( const progress_header& header ) override
   {
      for( const auto& p : header.properties ) {
         result.back().progress_properties.push_back( p.name );
      }
   }
   std::vector< planner_columns > result;
};

}  // namespace

std::string reference_version( const preamble& pre )
{
   if( !pre.library ) {
      return reference_schema::no_version;
   }
   // The reader takes the first word before "version" and the last word of the line.
   const std::string& lib = pre.library->value;
   std::string library = lib.substr( 0, lib.find( ' ' ) );
   std::string version = "version";
   if( pre.version ) {
      const std::string& v = pre.version->value;
      const std::size_t end = v.find_last_not_of( " \t" );
      if( end != std::string::npos ) {
         const std::size_t begin = v.find_last_of( " \t", end );
         version = v.substr( begin == std::string::npos ? 0 : begin + 1, end - ( begin == std::string::npos ? 0 : begin + 1 ) + 1 );
      }
   }
   return reference_schema::version_text( library, version );
}

struct writer::impl {
   impl( std::ostream& os, table t, nonfinite_form f ) : out( os ), which( t ), form( f ) {}

   output_buffer out;
   table which;
   nonfinite_form form;
   bool planned = false;
   bool header_written = false;
   std::string_view input;
   std::vector< std::string > columns;
   std::unordered_map< std::string, std::size_t > index;

   // The log being written: its experiment's id (the 1-based index of its preamble
   // among the writer's, or set_experiment_id's) and the run's index in its planner.
   std::int64_t experiment_id = 0;
   std::optional< std::int64_t > next_experiment_id;
   std::string experiment_id_text;
   std::size_t run_index = 0;
   // Runs of each planner name so far in this experiment: a planner whose runs are in
   // two blocks (spec/errors.md, E218) numbers them on, so that (experimentid, planner,
   // run) names one run; `block_base` is the first index of the current block.
   std::unordered_map< std::string, std::size_t > runs_of_planner;
   std::size_t* planner_runs = nullptr;
   std::size_t block_base = 0;
   bool planner_seen_before = false;
   std::string experiment;
   std::string planner;
   std::size_t fixed = 0;                      // leading columns that are not properties
   std::vector< std::size_t > column_of;       // property k -> column
   std::vector< value_kind > kind_of;          // property k -> its kind
   std::vector< unsigned > copied_of;          // property k -> the number classes copied as they are
   std::vector< std::string_view > row;        // cells by column
   std::vector< value_kind > row_kinds;
   // The run table's columns after the fixed ones: the property whose cell goes
   // there (the last one of that name), or -1; computed once per planner.
   std::vector< std::size_t > property_of;
   // The same for the runs rows' loop, with what it copies without write_field.
   struct column_plan {
      std::size_t property;   // or -1
      unsigned copied;        // the number classes copied as they are
      bool real;              // an integer gets ".0"
      bool boolean;           // "0" and "1" are copied
   };
   std::vector< column_plan > plan;
   bool repeated_column = false;               // two properties go to one column: slots decide
   std::vector< benchlog::detail::scanned_cell > cells;
   benchlog::detail::row_masks masks;   // of the row being scanned
   std::vector< std::vector< std::string_view > > samples;
   std::string row_prefix;                     // experiment,planner as the runs rows start

   void add_column( const std::string& name )
   {
      if( index.emplace( name, columns.size() ).second ) {
         columns.push_back( name );
      }
   }

   void start_columns()
   {
      columns.clear();
      index.clear();
      switch( which ) {
         case table::runs:
            add_column( "experimentid" );
            add_column( "experiment" );
            add_column( "planner" );
            add_column( "run" );
            break;
         case table::planners:
            add_column( "experimentid" );
            add_column( "experiment" );
            add_column( "planner" );
            break;
         case table::progress:
            add_column( "experimentid" );
            add_column( "experiment" );
            add_column( "planner" );
            add_column( "run" );
            add_column( "time" );   // second column of the progress table, as in the database
            break;
         case table::experiments:
            add_column( "id" );
            for( const char* c : fixed_experiment_columns ) {
               add_column( c );
            }
            break;
      }
      fixed = which == table::progress ? 4 : columns.size();   // "time" is a property column
   }

   void add_planners( const std::vector< planner_columns >& planners )
   {
      for( const auto& p : planners ) {
         const auto& names = which == table::runs ? p.run_properties : which == table::progress ? p.progress_properties : p.common_properties;
         for( const auto& n : names ) {
            add_column( which == table::planners ? n : run_column_name( n ) );
         }
      }
   }

   void header()
   {
      if( header_written ) {
         return;
      }
      header_written = true;
      for( std::size_t k = 0; k < columns.size(); ++k ) {
         if( k > 0 ) {
            out.put( ',' );
         }
         write_text( out, columns[ k ] );
      }
      out.put( '\n' );
   }

   void map_properties( const std::vector< property_decl >& properties )
   {
      column_of.clear();
      kind_of.clear();
      copied_of.clear();
      for( const auto& p : properties ) {
         const auto it = index.find( run_column_name( p.name ) );
         column_of.push_back( it == index.end() ? std::size_t( -1 ) : it->second );
         kind_of.push_back( kind_of_type( p.type ) );
         copied_of.push_back( benchlog::detail::copied_classes( kind_of.back() ) );
      }
      property_of.assign( columns.size(), std::size_t( -1 ) );
      repeated_column = false;
      for( std::size_t k = 0; k < column_of.size(); ++k ) {
         if( column_of[ k ] < columns.size() ) {
            repeated_column = repeated_column || property_of[ column_of[ k ] ] != std::size_t( -1 );
            property_of[ column_of[ k ] ] = k;
         }
      }
      plan.clear();
      for( std::size_t c = fixed; c < columns.size(); ++c ) {
         const std::size_t k = property_of[ c ];
         const value_kind kind = k < kind_of.size() ? kind_of[ k ] : value_kind::text;
         plan.push_back( { k, k < copied_of.size() ? copied_of[ k ] : 0u, kind == value_kind::real, kind == value_kind::boolean } );
      }
   }

   void clear_row()
   {
      row.assign( columns.size(), std::string_view() );
      row_kinds.assign( columns.size(), value_kind::text );
   }

   void emit_row()
   {
      for( std::size_t k = 0; k < row.size(); ++k ) {
         if( k > 0 ) {
            out.put( ',' );
         }
         write_field( out, row[ k ], row_kinds[ k ], form );
      }
      out.put( '\n' );
   }
};

writer::writer( std::ostream& out, table which, nonfinite_form form ) : m( std::make_unique< impl >( out, which, form ) ) {}
writer::~writer() = default;

const std::vector< std::string >& writer::columns() const noexcept
{
   return m->columns;
}

void writer::plan( const std::vector< const document* >& docs )
{
   m->start_columns();
   for( const document* doc : docs ) {
      if( m->which == table::experiments ) {
         for( const auto& p : doc->pre.experiment_properties ) {
            m->add_column( experiment_column_name( p.name ) );
         }
         continue;
      }
      std::vector< planner_columns > planners;
      header_collector collect;
      for( const auto& p : doc->planners ) {
         collect.on_planner_begin( p.header );
         if( p.progress ) {
            collect.on_progress_begin( p.progress->header );
         }
      }
      m->add_planners( collect.result );
   }
   m->planned = true;
}

void writer::write_header()
{
   if( !m->planned && m->columns.empty() ) {
      m->start_columns();
   }
   m->header();
}

void writer::on_begin( std::string_view /*name*/, std::string_view input )
{
   m->input = input;
}

void writer::set_experiment_id( std::int64_t id )
{
   m->next_experiment_id = id;
}

void writer::on_preamble( const preamble& pre, dialect /*detected*/ )
{
   m->experiment_id = m->next_experiment_id.value_or( m->experiment_id + 1 );
   m->next_experiment_id.reset();
   m->experiment_id_text = std::to_string( m->experiment_id );
   m->runs_of_planner.clear();
   m->planner_runs = nullptr;
   m->experiment = pre.experiment.value;
   if( !m->planned ) {
      m->start_columns();
      if( m->which == table::experiments ) {
         for( const auto& p : pre.experiment_properties ) {
            m->add_column( experiment_column_name( p.name ) );
         }
      }
      else {
         // The line after "<n> planners" starts the planner blocks.
         std::size_t start = pre.planner_count.pos.byte;
         const std::size_t nl = m->input.find( '\n', start );
         start = nl == std::string_view::npos ? m->input.size() : nl + 1;
         auto planners = scan_planners( m->input, start );
         if( !planners ) {
            // Counts that do not match the lines: let the parser find the blocks.
            header_collector collect;
            parse_string( m->input, "-", collect );
            planners = std::move( collect.result );
         }
         m->add_planners( *planners );
      }
      m->planned = true;
   }
   m->header();
   if( m->which == table::experiments ) {
      m->clear_row();
      auto set = [ & ]( const char* column, std::string_view text, value_kind kind ) {
         const std::size_t k = m->index.at( column );
         m->row[ k ] = text;
         m->row_kinds[ k ] = kind;
      };
      const std::string version = reference_version( pre );
      set( "id", m->experiment_id_text, value_kind::integer );
      for_each_experiment_cell( pre, version, set );
      for( const auto& p : pre.experiment_properties ) {
         const auto it = m->index.find( experiment_column_name( p.name ) );
         if( it != m->index.end() ) {
            m->row[ it->second ] = p.value;
            m->row_kinds[ it->second ] = kind_of_type( p.type );
         }
      }
      m->emit_row();
   }
}

void writer::on_planner_begin( const planner_header& header )
{
   m->planner = header.name.value;
   const auto [ at, fresh ] = m->runs_of_planner.emplace( m->planner, 0 );
   m->planner_seen_before = !fresh;
   m->planner_runs = &at->second;
   m->block_base = at->second;
   m->run_index = at->second;
   if( m->which == table::runs ) {
      m->map_properties( header.properties );
      std::ostringstream prefix;
      {
         output_buffer b( prefix, 256 );
         b.put( m->experiment_id_text );
         b.put( ',' );
         write_text( b, m->experiment );
         b.put( ',' );
         write_text( b, m->planner );
         b.put( ',' );
      }
      m->row_prefix = prefix.str();   // the run index follows
   }
   else if( m->which == table::planners && !m->planner_seen_before ) {   // one row per planner
      m->clear_row();
      m->row[ 0 ] = m->experiment_id_text;
      m->row_kinds[ 0 ] = value_kind::integer;
      m->row[ 1 ] = m->experiment;
      m->row[ 2 ] = m->planner;
      for( const auto& c : header.common ) {
         if( const auto it = m->index.find( c.name ); it != m->index.end() ) {
            m->row[ it->second ] = c.value;
         }
      }
      m->emit_row();
   }
}

void writer::on_run( const run_view& row )
{
   using benchlog::detail::number_class;
   if( m->planner_runs != nullptr ) {
      ++*m->planner_runs;
   }
   if( m->which != table::runs ) {
      return;
   }
   auto& out = m->out;
   auto& cells = m->cells;
   std::size_t text_size = 0;
   // Cells the writer scanned lie in the input, which may be read past them.
   const char* const readable = row.cells == nullptr ? benchlog::detail::readable_end( row.line, m->input ) : nullptr;
   benchlog::detail::cells_of_run( row, cells, m->masks, text_size, readable );
   const std::size_t n = m->columns.size();
   const std::size_t used = std::min( cells.size(), m->column_of.size() );
   const std::size_t run = m->run_index++;
   if( m->repeated_column ) {
      // Cells go to their columns in order, a later one of the same name winning.
      out.put( m->row_prefix );
      out.put( std::to_string( run ) );
      auto& slots = m->row;
      auto& kinds = m->row_kinds;
      slots.assign( n, std::string_view() );
      kinds.resize( n );
      for( std::size_t k = 0; k < used; ++k ) {
         const std::size_t c = m->column_of[ k ];
         if( c < n ) {
            slots[ c ] = cells[ k ].text();
            kinds[ c ] = m->kind_of[ k ];
         }
      }
      for( std::size_t c = m->fixed; c < n; ++c ) {
         out.put( ',' );
         write_field( out, slots[ c ], kinds[ c ], m->form );
      }
      out.put( '\n' );
      return;
   }
   // Room for what this loop copies without checks: the prefix, each cell with
   // ",", ".0", the line end, and the 16 bytes a move may write past a cell.
   const std::size_t room = m->row_prefix.size() + 20 + text_size + 3 * n + 1 + 16;
   out.reserve( room );
   // Plain pointers: the stores through w could alias a vector's own.
   const auto* const cell_at = cells.data();
   const auto* const plan_begin = m->plan.data();
   const auto* const plan_end = plan_begin + m->plan.size();
   const auto loop = [ & ]( auto whole_moves ) {
      char* w = benchlog::detail::copy_piece( out.cursor(), m->row_prefix );
      w = std::to_chars( w, w + 20, run ).ptr;
      for( const auto* column_at = plan_begin; column_at != plan_end; ++column_at ) {
         const auto& column = *column_at;
         *w++ = ',';
         const std::size_t k = column.property;
         if( k >= used ) {
            continue;   // no such property, or a short row: an empty field
         }
         const auto& cell = cell_at[ k ];
         // The numbers and booleans write_field copies as they are, without scanning them again.
         if( benchlog::detail::copied( column.copied, cell.kind ) || ( column.boolean && cell.kind == number_class::integer && cell.size == 1 && cell.data[ 0 ] < '2' ) ) {
            w = benchlog::detail::put_cell( w, cell, whole_moves );
            w = benchlog::detail::put_point_zero_if( w, column.real & ( cell.kind == number_class::integer ) );
            continue;
         }
         out.advance( w );
         write_field( out, cell.text(), m->kind_of[ k ], m->form );
         out.reserve( room );
         w = out.cursor();
      }
      *w++ = '\n';
      out.advance( w );
   };
   benchlog::detail::with_moves( row.line, readable, loop );
}

void writer::on_progress_begin( const progress_header& header )
{
   if( m->which == table::progress ) {
      m->map_properties( header.properties );
   }
}

void writer::on_progress_run( const progress_run_view& row )
{
   if( m->which != table::progress ) {
      return;
   }
   auto& out = m->out;
   const std::string run = std::to_string( m->block_base + row.index );
   const std::size_t n = m->columns.size();
   if( row.samples == nullptr ) {
      m->samples.resize( benchlog::detail::split_progress_row( row.line, m->samples ) );
   }
   for( const auto& sample : row.samples != nullptr ? *row.samples : m->samples ) {
      out.put( m->experiment_id_text );
      out.put( ',' );
      write_text( out, m->experiment );
      out.put( ',' );
      write_text( out, m->planner );
      out.put( ',' );
      out.put( run );
      m->row.assign( n, std::string_view() );
      m->row_kinds.resize( n );
      for( std::size_t k = 0; k < sample.size() && k < m->column_of.size(); ++k ) {
         const std::size_t c = m->column_of[ k ];
         if( c < n ) {
            m->row[ c ] = sample[ k ];
            m->row_kinds[ c ] = m->kind_of[ k ];
         }
      }
      for( std::size_t c = m->fixed; c < n; ++c ) {
         out.put( ',' );
         write_field( out, m->row[ c ], m->row_kinds[ c ], m->form );
      }
      out.put( '\n' );
   }
}

void writer::on_end( const layout& /*lines*/ )
{
   m->out.drain();
}

}  // namespace benchlog::csv
