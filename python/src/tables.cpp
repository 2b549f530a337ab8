// Typed columns of a log's tables (tables.hpp).
#include "tables.hpp"

#include <pybind11/numpy.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "benchlog/columns.hpp"
#include "benchlog/value.hpp"
#include "bindings.hpp"

namespace benchlog::python {

namespace {

constexpr double missing_real = std::numeric_limits< double >::quiet_NaN();

column_kind kind_for( value_kind k ) noexcept
{
   switch( k ) {
      case value_kind::boolean:
         return column_kind::boolean;
      case value_kind::integer:
      case value_kind::enum_index:
         return column_kind::integer;
      case value_kind::real:
         return column_kind::real;
      default:
         return column_kind::text;
   }
}

class table_builder {
public:
   table_builder( std::vector< std::string > names, const std::vector< std::string >& text_only )
   {
      for( auto& n : names ) {
         index.emplace( n, columns.size() );
         column c;
         c.name = std::move( n );
         columns.push_back( std::move( c ) );
      }
      for( const auto& n : text_only ) {
         if( const auto it = index.find( n ); it != index.end() ) {
            forced.push_back( it->second );
         }
      }
   }

   std::size_t find( const std::string& name ) const
   {
      const auto it = index.find( name );
      return it == index.end() ? std::size_t( -1 ) : it->second;
   }

   // The first declaration of a column gives its starting kind. An ENUM column
   // stays one (a Categorical) while every declaration names the same enum.
   void declare( std::size_t c, value_kind k, const enum_decl* e = nullptr )
   {
      if( c >= columns.size() ) {
         return;
      }
      if( !declared( c ) ) {
         seen.resize( columns.size() );
         seen[ c ] = 1;
         columns[ c ].kind = kind_for( k );
         columns[ c ].enumeration = k == value_kind::enum_index ? e : nullptr;
      }
      else if( columns[ c ].enumeration != e ) {
         columns[ c ].enumeration = nullptr;
      }
   }

   void finish_declarations()
   {
      for( const std::size_t c : forced ) {
         columns[ c ].kind = column_kind::text;
      }
   }

   void append_missing( std::size_t c )
   {
      column& col = columns[ c ];
      switch( col.kind ) {
         case column_kind::real:
            col.reals.push_back( missing_real );
            break;
         case column_kind::boolean:
         case column_kind::integer:
            col.integers.push_back( 0 );
            col.missing.push_back( 1 );
            break;
         case column_kind::text:
            col.texts.emplace_back();
            break;
      }
   }

   void append_text( std::size_t c, std::string_view s )
   {
      columns[ c ].texts.push_back( s.empty() ? std::string_view() : s );
   }

   // A cell of a property declared as `k`.
   void append( std::size_t c, std::string_view cell, value_kind k )
   {
      column& col = columns[ c ];
      if( col.as_text ) {
         return;
      }
      if( col.kind == column_kind::text ) {
         append_text( c, cell );
         return;
      }
      const typed_value v = interpret( cell, k );
      switch( v.t ) {
         case typed_value::tag::missing:
            append_missing( c );
            return;
         case typed_value::tag::boolean:
            append_number( col, v.b ? 1 : 0, double( v.b ), column_kind::boolean );
            return;
         case typed_value::tag::integer:
            append_number( col, v.i, double( v.i ), column_kind::integer );
            return;
         case typed_value::tag::real:
            append_number( col, 0, v.r, column_kind::real );
            return;
         case typed_value::tag::nan:
            append_number( col, 0, std::numeric_limits< double >::quiet_NaN(), column_kind::real );
            return;
         case typed_value::tag::pos_inf:
            append_number( col, 0, HUGE_VAL, column_kind::real );
            return;
         case typed_value::tag::neg_inf:
            append_number( col, 0, -HUGE_VAL, column_kind::real );
            return;
         case typed_value::tag::text:
         case typed_value::tag::invalid:
            col.as_text = true;   // not a number of any kind: the column is built again as text
            return;
      }
   }

   std::vector< column > columns;
   std::vector< std::uint8_t > seen;

private:
   bool declared( std::size_t c ) const { return c < seen.size() && seen[ c ] != 0; }

   // A number of kind `k` into a column of kind col.kind, widening the column if needed.
   static void append_number( column& col, std::int64_t i, double r, column_kind k )
   {
      if( k > col.kind ) {
         widen( col, k );
      }
      if( col.kind == column_kind::real ) {
         col.reals.push_back( r );
      }
      else {
         col.integers.push_back( i );
         col.missing.push_back( 0 );
      }
   }

   static void widen( column& col, column_kind k )
   {
      if( k == column_kind::real ) {
         col.reals.resize( col.integers.size() );
         for( std::size_t i = 0; i < col.integers.size(); ++i ) {
            col.reals[ i ] = col.missing[ i ] != 0 ? missing_real : double( col.integers[ i ] );
         }
         col.integers = {};
         col.missing = {};
      }
      col.kind = k;   // boolean -> integer keeps the 0/1 values
      col.enumeration = nullptr;
   }

   std::unordered_map< std::string, std::size_t > index;
   std::vector< std::size_t > forced;
};

// Maps the properties of one planner (or its progress section) to columns; a
// later property that becomes the same column wins, as in the CSV.
struct property_map {
   std::vector< std::size_t > column_of;
   std::vector< value_kind > kind_of;
   std::vector< std::size_t > absent;   // property columns this planner does not fill

   property_map( table_builder& b, const std::vector< property_decl >& properties, std::size_t first_property_column )
   {
      std::vector< std::uint8_t > used( b.columns.size() );
      for( const auto& p : properties ) {
         std::size_t c = b.find( run_column_name( p.name ) );
         if( c < first_property_column ) {
            c = std::size_t( -1 );   // a property named as a key ("run"): the key's column
         }
         for( auto& earlier : column_of ) {
            if( earlier == c ) {
               earlier = std::size_t( -1 );
            }
         }
         column_of.push_back( c );
         kind_of.push_back( kind_of_type( p.type ) );
         if( c < used.size() ) {
            used[ c ] = 1;
         }
      }
      for( std::size_t c = first_property_column; c < b.columns.size(); ++c ) {
         if( used[ c ] == 0 ) {
            absent.push_back( c );
         }
      }
   }

   template< typename Cells >
   void append( table_builder& b, const Cells& cells ) const
   {
      for( std::size_t k = 0; k < column_of.size(); ++k ) {
         if( column_of[ k ] < b.columns.size() ) {
            b.append( column_of[ k ], k < cells.size() ? std::string_view( cells[ k ] ) : std::string_view(), kind_of[ k ] );
         }
      }
      for( const std::size_t c : absent ) {
         b.append_missing( c );
      }
   }
};

void declare_properties( table_builder& b, const std::vector< property_decl >& properties, const document& doc )
{
   for( const auto& p : properties ) {
      const value_kind k = kind_of_type( p.type );
      b.declare( b.find( run_column_name( p.name ) ), k, k == value_kind::enum_index ? enum_named( doc, p.name ) : nullptr );
   }
}

// The kind of a parameter column: its widest value (a boolean and a number: text).
value_kind parameter_column_kind( const document& doc, const std::string& name )
{
   bool any = false;
   bool boolean = false;
   value_kind widest = value_kind::integer;
   for( const auto& p : doc.planners ) {
      for( const auto& c : p.header.common ) {
         if( c.name != name || c.value.empty() ) {
            continue;
         }
         const value_kind k = parameter_kind( c.value );
         if( k == value_kind::text ) {
            return value_kind::text;
         }
         any = true;
         boolean = boolean || k == value_kind::boolean;
         if( k == value_kind::real ) {
            widest = value_kind::real;
         }
         else if( k == value_kind::integer && boolean ) {
            return value_kind::text;
         }
      }
   }
   if( !any ) {
      return value_kind::text;
   }
   if( boolean ) {
      return widest == value_kind::integer ? value_kind::boolean : value_kind::text;
   }
   return widest;
}

// The key columns a table starts with (spec/csv.md): experimentid, experiment,
// planner and, in runs and progress, run. Found by name, so that a CSV writer
// with or without some of them gives the same table.
struct keys {
   std::size_t id = std::size_t( -1 ), experiment = std::size_t( -1 ), planner = std::size_t( -1 ), run = std::size_t( -1 );
   std::size_t first_property = 0;   // the columns before it are keys

   keys( table_builder& b, bool with_run )
   {
      const auto leading = [ & ]( const char* name, std::size_t& at ) {
         if( first_property < b.columns.size() && b.columns[ first_property ].name == name ) {
            at = first_property++;
         }
      };
      leading( "experimentid", id );
      leading( "experiment", experiment );
      leading( "planner", planner );
      if( with_run ) {
         leading( "run", run );
      }
      for( const std::size_t c : { id, run } ) {
         b.declare( c, value_kind::integer );
      }
   }

   // The experiment of a log is experiment 1, as `benchlog convert --to csv` numbers it.
   void append( table_builder& b, std::string_view experiment_name, std::string_view planner_name, std::size_t run_index ) const
   {
      append_integer( b, id, 1 );
      if( experiment < b.columns.size() ) {
         b.append_text( experiment, experiment_name );
      }
      if( planner < b.columns.size() ) {
         b.append_text( planner, planner_name );
      }
      append_integer( b, run, std::int64_t( run_index ) );
   }

private:
   static void append_integer( table_builder& b, std::size_t c, std::int64_t v )
   {
      if( c < b.columns.size() ) {
         b.columns[ c ].integers.push_back( v );
         b.columns[ c ].missing.push_back( 0 );
      }
   }
};

void fill( table_builder& b, const document& doc, csv::table which )
{
   const std::string& experiment = doc.pre.experiment.value;
   switch( which ) {
      case csv::table::runs: {
         const keys key( b, true );
         for( const auto& p : doc.planners ) {
            declare_properties( b, p.header.properties, doc );
         }
         b.finish_declarations();
         for( const auto& p : doc.planners ) {
            const property_map map( b, p.header.properties, key.first_property );
            for( std::size_t run = 0; run < p.runs.size(); ++run ) {
               key.append( b, experiment, p.header.name.value, run );
               map.append( b, p.runs[ run ].values );
            }
         }
         return;
      }
      case csv::table::progress: {
         const keys key( b, true );   // "time" is a property column
         for( const auto& p : doc.planners ) {
            if( p.progress ) {
               declare_properties( b, p.progress->header.properties, doc );
            }
         }
         b.finish_declarations();
         for( const auto& p : doc.planners ) {
            if( !p.progress ) {
               continue;
            }
            const property_map map( b, p.progress->header.properties, key.first_property );
            for( std::size_t run = 0; run < p.progress->runs.size(); ++run ) {
               for( const auto& sample : p.progress->runs[ run ].samples ) {
                  key.append( b, experiment, p.header.name.value, run );
                  map.append( b, sample );
               }
            }
         }
         return;
      }
      case csv::table::planners: {
         // Parameters are untyped in a log: each column typed by its values.
         const keys key( b, false );
         std::vector< value_kind > kinds( b.columns.size(), value_kind::text );
         for( std::size_t k = key.first_property; k < b.columns.size(); ++k ) {
            kinds[ k ] = parameter_column_kind( doc, b.columns[ k ].name );
            b.declare( k, kinds[ k ] );
         }
         b.finish_declarations();
         for( const auto& p : doc.planners ) {
            std::vector< std::string_view > row( b.columns.size() );
            for( const auto& c : p.header.common ) {
               if( const std::size_t k = b.find( c.name ); k < row.size() ) {
                  row[ k ] = c.value;
               }
            }
            key.append( b, experiment, p.header.name.value, 0 );
            for( std::size_t k = key.first_property; k < row.size(); ++k ) {
               b.append( k, row[ k ], kinds[ k ] );
            }
         }
         return;
      }
      case csv::table::experiments: {
         // The cells of csv::writer's experiments row (spec/csv.md), typed.
         const preamble& pre = doc.pre;
         std::string_view version;
         if( const std::size_t k = b.find( "version" ); k < b.columns.size() ) {
            version = b.columns[ k ].owned.emplace_back( csv::reference_version( pre ) );
         }
         std::vector< std::pair< std::string_view, value_kind > > row( b.columns.size(), { std::string_view(), value_kind::text } );
         auto set = [ & ]( const std::string& name, std::string_view cell, value_kind kind, const enum_decl* e = nullptr ) {
            if( const std::size_t k = b.find( name ); k < row.size() ) {
               row[ k ] = { cell, kind };
               b.declare( k, kind, e );
            }
         };
         set( "id", "1", value_kind::integer );   // experiment 1, as the keys of the other tables
         csv::for_each_experiment_cell( pre, version, set );
         for( const auto& p : pre.experiment_properties ) {
            const value_kind kind = kind_of_type( p.type );
            set( experiment_column_name( p.name ), p.value, kind, kind == value_kind::enum_index ? enum_named( doc, p.name ) : nullptr );
         }
         b.finish_declarations();
         for( std::size_t k = 0; k < row.size(); ++k ) {
            b.append( k, row[ k ].first, row[ k ].second );
         }
         return;
      }
   }
}

// A NumPy array that owns a moved std::vector (no copy).
template< typename T, typename U = T >
py::array owned_array( std::vector< U >&& values )
{
   auto* heap = new std::vector< U >( std::move( values ) );
   py::capsule owner( heap, []( void* p ) { delete static_cast< std::vector< U >* >( p ); } );
   return py::array_t< T >( { py::ssize_t( heap->size() ) }, { py::ssize_t( sizeof( U ) ) }, reinterpret_cast< const T* >( heap->data() ), owner );
}

}  // namespace

const enum_decl* enum_named( const document& doc, std::string_view name ) noexcept
{
   for( const auto& e : doc.pre.enums ) {
      if( e.name == name ) {
         return &e;
      }
   }
   return nullptr;
}

value_kind parameter_kind( std::string_view cell ) noexcept
{
   if( cell == "true" || cell == "false" ) {
      return value_kind::boolean;
   }
   if( is_integer_text( cell ) ) {
      return parse_int64( cell ) ? value_kind::integer : value_kind::real;   // beyond 64 bits: a float
   }
   return is_real_text( cell ) ? value_kind::real : value_kind::text;
}

std::vector< column > build_table( const document& doc, csv::table which )
{
   // The header row of the CSV writer: the same names in the same order.
   std::ostringstream unused;
   csv::writer header( unused, which );
   header.plan( { &doc } );
   std::vector< std::string > names = header.columns();
   // The keys a CSV writer without them lacks: experimentid (experiments: id) first,
   // run after planner in the runs table (unless a run property is named so).
   const auto absent = [ & ]( const char* name ) { return std::find( names.begin(), names.end(), name ) == names.end(); };
   if( which == csv::table::experiments ) {
      if( absent( "id" ) ) {
         names.insert( names.begin(), "id" );
      }
   }
   else if( absent( "experimentid" ) ) {
      names.insert( names.begin(), "experimentid" );
   }
   if( which == csv::table::runs && absent( "run" ) ) {
      names.insert( names.begin() + 3, "run" );
   }

   std::vector< std::string > text_only;
   for( int attempt = 0; attempt < 2; ++attempt ) {
      table_builder b( names, text_only );
      fill( b, doc, which );
      text_only.clear();
      for( const auto& c : b.columns ) {
         if( c.as_text ) {
            text_only.push_back( c.name );
         }
      }
      if( text_only.empty() || attempt == 1 ) {
         return std::move( b.columns );
      }
   }
   return {};
}

py::list to_python( std::vector< column >&& columns )
{
   py::list out;
   for( auto& c : columns ) {
      switch( c.kind ) {
         case column_kind::real:
            out.append( py::make_tuple( c.name, "real", owned_array< double >( std::move( c.reals ) ), py::none(), py::none() ) );
            break;
         case column_kind::integer: {
            py::object labels = py::none();
            if( c.enumeration != nullptr ) {
               py::list l;
               for( const auto& v : c.enumeration->values ) {
                  l.append( text( v ) );
               }
               labels = l;
            }
            out.append( py::make_tuple( c.name, labels.is_none() ? "integer" : "enum", owned_array< std::int64_t >( std::move( c.integers ) ),
               owned_array< bool, std::uint8_t >( std::move( c.missing ) ), labels ) );
            break;
         }
         case column_kind::boolean: {
            std::vector< std::uint8_t > values( c.integers.size() );
            for( std::size_t i = 0; i < values.size(); ++i ) {
               values[ i ] = c.integers[ i ] != 0 ? 1 : 0;
            }
            out.append( py::make_tuple( c.name, "boolean", owned_array< bool, std::uint8_t >( std::move( values ) ), owned_array< bool, std::uint8_t >( std::move( c.missing ) ), py::none() ) );
            break;
         }
         case column_kind::text: {
            // Consecutive cells with the same text (experiment, planner) share one str.
            py::list values( c.texts.size() );
            py::object previous = py::none();
            std::string_view previous_text;
            for( std::size_t i = 0; i < c.texts.size(); ++i ) {
               const std::string_view t = c.texts[ i ];
               if( t.data() == nullptr ) {
                  values[ i ] = py::none();
                  continue;
               }
               if( previous.is_none() || t != previous_text ) {
                  previous = text( t );
                  previous_text = t;
               }
               values[ i ] = previous;
            }
            out.append( py::make_tuple( c.name, "text", std::move( values ), py::none(), py::none() ) );
            break;
         }
      }
   }
   return out;
}

}  // namespace benchlog::python
