// render(): the plots and tables of the page, in every download format. One file
// over 700 lines: every kind shares the selection walk and the CSV helpers above it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "benchlog/compare.hpp"
#include "charts.hpp"
#include "plots.hpp"
#include "statistics.hpp"
#include "text.hpp"
#include "views.hpp"

namespace benchlog::serve::detail {

using report::detail::box_summary;
using report::detail::format_exact;
using report::detail::mean_interval;

namespace {

constexpr double nan = std::numeric_limits< double >::quiet_NaN();

bool get_flag( const parameters& p, const std::string& key, bool fallback )
{
   const auto it = p.find( key );
   if( it == p.end() || it->second.empty() ) {
      return fallback;
   }
   if( it->second != "0" && it->second != "1" ) {
      throw bad_request( key + " must be 0 or 1, not \"" + it->second + "\"" );
   }
   return it->second == "1";
}

double get_number( const parameters& p, const std::string& key, double fallback, double lo, double hi )
{
   const auto it = p.find( key );
   if( it == p.end() || it->second.empty() ) {
      return fallback;
   }
   char* end = nullptr;
   const double v = std::strtod( it->second.c_str(), &end );
   if( end != it->second.c_str() + it->second.size() || !( v >= lo && v <= hi ) ) {
      throw bad_request( key + " must be a number from " + format_exact( lo ) + " to " + format_exact( hi ) + ", not \"" + it->second + "\"" );
   }
   return v;
}

struct context {
   store& db;
   std::shared_ptr< const catalog > cat;
   selection sel;
   std::shared_ptr< const std::vector< run_block > > blocks;
   bool csv = false;
   chart_frame frame;
   parameters params;
};

// The planners that have runs in the selection, in catalog order.
struct cell_values {
   std::vector< double > values;          // usable values
   std::vector< std::int64_t > ids;       // their runs
   std::size_t runs = 0;
};
using grid = std::vector< std::vector< cell_values > >;   // [panel][planner position]

std::vector< std::size_t > positions( const context& x )
{
   std::vector< std::size_t > pos( x.cat->planners.size(), SIZE_MAX );
   for( std::size_t i = 0; i < x.sel.planners.size(); ++i ) {
      pos[ x.sel.planners[ i ] ] = i;
   }
   return pos;
}

template< typename F >
void for_each_run( const context& x, F&& f )
{
   const auto pos = positions( x );
   for( auto e : x.sel.experiments ) {
      const auto& b = ( *x.blocks )[ e ];
      for( std::size_t r = 0; r < b.ids.size(); ++r ) {
         const int g = group_of( x.sel, e, b.config[ r ] );
         if( g < 0 || pos[ b.planner[ r ] ] == SIZE_MAX ) {
            continue;
         }
         f( e, r, static_cast< std::size_t >( g ), pos[ b.planner[ r ] ] );
      }
   }
}

grid gather( const context& x, const std::string& attribute )
{
   const auto col = x.db.column( attribute );
   grid out( x.sel.groups.size(), std::vector< cell_values >( x.sel.planners.size() ) );
   for_each_run( x, [ & ]( std::size_t e, std::size_t r, std::size_t g, std::size_t p ) {
      auto& c = out[ g ][ p ];
      ++c.runs;
      const double v = ( *col )[ e ][ r ];
      if( !std::isnan( v ) ) {
         c.values.push_back( v );
         c.ids.push_back( ( *x.blocks )[ e ].ids[ r ] );
      }
   } );
   return out;
}

// Planner positions with runs in some panel.
std::vector< std::size_t > present( const grid& g )
{
   std::vector< std::size_t > out;
   for( std::size_t p = 0; !g.empty() && p < g[ 0 ].size(); ++p ) {
      if( std::any_of( g.begin(), g.end(), [ & ]( const auto& row ) { return row[ p ].runs > 0; } ) ) {
         out.push_back( p );
      }
   }
   return out;
}

const std::string& planner_label( const context& x, std::size_t position )
{
   return x.cat->planners[ x.sel.planners[ position ] ].label;
}

std::string csv_row( const std::vector< std::string >& cells )
{
   std::string out;
   for( std::size_t i = 0; i < cells.size(); ++i ) {
      out += ( i ? "," : "" ) + csv_cell( cells[ i ] );
   }
   return out + "\r\n";
}

bool separate( const context& x )
{
   return !x.sel.separate.empty();
}

// CSV columns common to every plot: the panel (when drawn apart) and the planner.
std::vector< std::string > head( const context& x, std::vector< std::string > rest )
{
   std::vector< std::string > h;
   if( separate( x ) ) {
      h.push_back( "panel" );
   }
   h.push_back( "planner" );
   h.insert( h.end(), rest.begin(), rest.end() );
   return h;
}

std::vector< std::string > lead( const context& x, std::size_t g, std::size_t p, std::vector< std::string > rest )
{
   std::vector< std::string > h;
   if( separate( x ) ) {
      h.push_back( x.sel.groups[ g ] );
   }
   h.push_back( planner_label( x, p ) );
   h.insert( h.end(), rest.begin(), rest.end() );
   return h;
}

struct output {
   std::string svg;
   std::string csv;
};

const attribute_info& require_attribute( const context& x, const std::string& fallback )
{
   const std::string name = x.sel.attribute.empty() ? fallback : x.sel.attribute;
   const auto* a = x.cat->find_attribute( name );
   if( a == nullptr ) {
      std::vector< std::string > names;
      for( const auto& at : x.cat->attributes ) {
         names.push_back( at.name );
      }
      throw bad_request( "no run attribute \"" + name + "\"; the attributes are " + [ & ] {
         std::string s;
         for( const auto& n : names ) {
            s += ( s.empty() ? "" : ", " ) + n;
         }
         return s;
      }() );
   }
   return *a;
}

std::string default_attribute( const catalog& c )
{
   for( const char* n : { "time", "total_time" } ) {
      if( c.find_attribute( n ) != nullptr ) {
         return n;
      }
   }
   return c.attributes.empty() ? std::string() : c.attributes.front().name;
}

std::string axis_label( const std::string& column )
{
   const std::string unit = report::detail::attribute_unit( column );
   return report::detail::attribute_label( column ) + ( unit.empty() ? "" : " (" + unit + ")" );
}

box_item box_of( const context& x, std::size_t p, cell_values c, bool outliers, const std::string& variant )
{
   box_item b;
   b.planner = planner_label( x, p );
   b.colour = x.sel.planners[ p ];
   b.variant = variant;
   b.runs = c.runs;
   b.summary = report::detail::summarise( c.values );
   if( outliers ) {
      for( double v : c.values ) {
         if( v < b.summary.whisker_low || v > b.summary.whisker_high ) {
            b.outliers.push_back( v );
         }
      }
   }
   return b;
}

// Enum categories: the labels of the enums table, then values it does not describe.
std::vector< category > enum_categories( const attribute_info& a, const grid& g, std::vector< double >& values )
{
   std::set< double > seen;
   for( const auto& row : g ) {
      for( const auto& c : row ) {
         seen.insert( c.values.begin(), c.values.end() );
      }
   }
   for( const auto& [ v, label ] : a.labels ) {
      seen.insert( static_cast< double >( v ) );
   }
   // A qualitative palette for the categories (status: 10 values).
   static const char* const colours[] = { "#4477AA", "#EE6677", "#228833", "#CCBB44", "#66CCEE", "#AA3377", "#BBBBBB", "#332288", "#DDCC77", "#117733", "#882255", "#44AA99" };
   std::vector< category > out;
   for( double v : seen ) {
      const auto it = std::isfinite( v ) && v == std::floor( v ) ? a.labels.find( static_cast< std::int64_t >( v ) ) : a.labels.end();
      const std::string name = it != a.labels.end() ? it->second : "value " + format_exact( v );
      out.push_back( { name + " (" + format_exact( v ) + ")", colours[ out.size() % std::size( colours ) ], name, format_exact( v ) } );
      values.push_back( v );
   }
   out.push_back( { "no value", "#EEEEEE", "no value", "" } );
   return out;
}

output performance( context& x )
{
   const auto& a = require_attribute( x, default_attribute( *x.cat ) );
   x.frame.attribute = a.name;
   const grid g = gather( x, a.name );
   const auto planners = present( g );
   output o;
   if( a.kind == attribute_kind::text ) {
      throw bad_request( "attribute " + a.name + " holds text: there is nothing to plot" );
   }
   if( a.kind == attribute_kind::enumeration ) {
      std::vector< double > values;
      const auto categories = enum_categories( a, g, values );
      std::vector< panel< stack_item > > panels;
      if( x.csv ) {
         o.csv = csv_row( head( x, { "value", "label", "runs" } ) );
      }
      for( std::size_t gi = 0; gi < g.size(); ++gi ) {
         panel< stack_item > pn{ x.sel.groups[ gi ], {} };
         for( auto p : planners ) {
            stack_item it{ planner_label( x, p ), x.sel.planners[ p ], std::vector< std::size_t >( categories.size(), 0 ) };
            for( double v : g[ gi ][ p ].values ) {
               it.counts[ static_cast< std::size_t >( std::lower_bound( values.begin(), values.end(), v ) - values.begin() ) ]++;
            }
            it.counts.back() = g[ gi ][ p ].runs - g[ gi ][ p ].values.size();
            for( std::size_t k = 0; x.csv && k < categories.size(); ++k ) {
               if( it.counts[ k ] > 0 ) {
                  o.csv += csv_row( lead( x, gi, p, { k < values.size() ? format_exact( values[ k ] ) : "", categories[ k ].label, std::to_string( it.counts[ k ] ) } ) );
               }
            }
            pn.items.push_back( std::move( it ) );
         }
         panels.push_back( std::move( pn ) );
      }
      o.svg = stack_chart( x.frame, panels, categories );
      return o;
   }
   if( a.kind == attribute_kind::boolean ) {
      std::vector< panel< share_item > > panels;
      if( x.csv ) {
         o.csv = csv_row( head( x, { "runs", "values", "true", "share" } ) );
      }
      for( std::size_t gi = 0; gi < g.size(); ++gi ) {
         panel< share_item > pn{ x.sel.groups[ gi ], {} };
         for( auto p : planners ) {
            const auto& c = g[ gi ][ p ];
            share_item it{ planner_label( x, p ), x.sel.planners[ p ], c.runs, c.values.size(), static_cast< std::size_t >( std::count_if( c.values.begin(), c.values.end(), []( double v ) { return v != 0; } ) ) };
            if( x.csv ) {
               o.csv += csv_row( lead( x, gi, p, { std::to_string( it.runs ), std::to_string( it.values ), std::to_string( it.trues ), it.values ? format_exact( double( it.trues ) / double( it.values ) ) : "" } ) );
            }
            pn.items.push_back( std::move( it ) );
         }
         panels.push_back( std::move( pn ) );
      }
      o.svg = share_chart( x.frame, panels );
      return o;
   }
   const bool outliers = get_flag( x.params, "outliers", true );
   std::vector< panel< box_item > > panels;
   if( x.csv ) {
      o.csv = csv_row( head( x, { "runid", a.name } ) );
   }
   for( std::size_t gi = 0; gi < g.size(); ++gi ) {
      panel< box_item > pn{ x.sel.groups[ gi ], {} };
      for( auto p : planners ) {
         const auto& c = g[ gi ][ p ];
         for( std::size_t k = 0; x.csv && k < c.values.size(); ++k ) {
            o.csv += csv_row( lead( x, gi, p, { std::to_string( c.ids[ k ] ), format_exact( c.values[ k ] ) } ) );
         }
         pn.items.push_back( box_of( x, p, c, outliers, "" ) );
      }
      panels.push_back( std::move( pn ) );
   }
   o.svg = box_chart( x.frame, panels, axis_label( a.name ) );
   return o;
}

output cdf( context& x )
{
   const auto& a = require_attribute( x, default_attribute( *x.cat ) );
   x.frame.attribute = a.name;
   if( a.kind == attribute_kind::text || a.kind == attribute_kind::enumeration ) {
      throw bad_request( "the CDF needs a numeric attribute; " + a.name + " is " + kind_name( a.kind ) );
   }
   grid g = gather( x, a.name );
   const auto planners = present( g );
   output o;
   if( x.csv ) {
      o.csv = csv_row( head( x, { a.name, "share of runs" } ) );
   }
   std::vector< panel< cdf_item > > panels;
   for( std::size_t gi = 0; gi < g.size(); ++gi ) {
      panel< cdf_item > pn{ x.sel.groups[ gi ], {} };
      for( auto p : planners ) {
         auto& c = g[ gi ][ p ];
         std::sort( c.values.begin(), c.values.end() );
         for( std::size_t k = 0; x.csv && k < c.values.size(); ++k ) {
            o.csv += csv_row( lead( x, gi, p, { format_exact( c.values[ k ] ), format_exact( double( k + 1 ) / double( std::max< std::size_t >( 1, c.runs ) ) ) } ) );
         }
         pn.items.push_back( cdf_item{ planner_label( x, p ), x.sel.planners[ p ], std::move( c.values ), c.runs } );
      }
      panels.push_back( std::move( pn ) );
   }
   o.svg = cdf_chart( x.frame, panels, axis_label( a.name ) );
   return o;
}

output simplification( context& x )
{
   std::string base = x.sel.attribute.empty() ? "solution_length" : x.sel.attribute;
   for( const char* prefix : { "simplified_", "simplified " } ) {
      if( base.rfind( prefix, 0 ) == 0 ) {
         base = base.substr( std::string( prefix ).size() );
      }
   }
   const std::string after = "simplified_" + base;
   if( x.cat->find_attribute( base ) == nullptr || x.cat->find_attribute( after ) == nullptr ) {
      std::string pairs;
      for( const auto& a : x.cat->attributes ) {
         if( a.name.rfind( "simplified_", 0 ) == 0 && x.cat->find_attribute( a.name.substr( 11 ) ) != nullptr ) {
            pairs += ( pairs.empty() ? "" : ", " ) + a.name.substr( 11 );
         }
      }
      throw bad_request( "no attribute pair " + base + " / " + after + "; the attributes with a simplified value are: " + ( pairs.empty() ? "none" : pairs ) );
   }
   x.frame.attribute = base;
   const grid before_g = gather( x, base );
   const grid after_g = gather( x, after );
   const auto planners = present( before_g );
   const bool outliers = get_flag( x.params, "outliers", true );
   output o;
   if( x.csv ) {
      o.csv = csv_row( head( x, { "runid", base, after } ) );
   }
   const auto col_a = x.db.column( base );
   const auto col_b = x.db.column( after );
   if( x.csv ) {
      for_each_run( x, [ & ]( std::size_t e, std::size_t r, std::size_t g, std::size_t p ) {
         const double a = ( *col_a )[ e ][ r ], b = ( *col_b )[ e ][ r ];
         if( !std::isnan( a ) || !std::isnan( b ) ) {
            o.csv += csv_row( lead( x, g, p, { std::to_string( ( *x.blocks )[ e ].ids[ r ] ), std::isnan( a ) ? "" : format_exact( a ), std::isnan( b ) ? "" : format_exact( b ) } ) );
         }
      } );
   }
   std::vector< panel< box_item > > panels;
   for( std::size_t gi = 0; gi < before_g.size(); ++gi ) {
      panel< box_item > pn{ x.sel.groups[ gi ], {} };
      for( auto p : planners ) {
         pn.items.push_back( box_of( x, p, before_g[ gi ][ p ], outliers, "" ) );
         pn.items.push_back( box_of( x, p, after_g[ gi ][ p ], outliers, "simplified" ) );
      }
      panels.push_back( std::move( pn ) );
   }
   o.svg = box_chart( x.frame, panels, axis_label( base ) );
   return o;
}

output progress( context& x )
{
   const auto& columns = x.cat->progress_columns;
   if( columns.empty() ) {
      throw bad_request( "the database has no progress attributes" );
   }
   std::string column = x.sel.attribute;
   if( std::find( columns.begin(), columns.end(), column ) == columns.end() ) {
      // The page's attribute is a run attribute: take the first progress attribute
      // (best cost when there is one) unless it names a progress attribute.
      const auto best = std::find( columns.begin(), columns.end(), "best_cost" );
      column = best != columns.end() ? *best : columns.front();
      if( !x.sel.attribute.empty() && x.params.count( "progress_strict" ) != 0 ) {
         throw bad_request( "no progress attribute \"" + x.sel.attribute + "\"" );
      }
   }
   x.frame.attribute = column;
   const double opacity = get_number( x.params, "opacity", 0.15, 0, 1 );
   const bool points = get_flag( x.params, "points", true );
   const auto pos = positions( x );
   struct row_ref {
      std::size_t g, p;
      std::shared_ptr< const progress_rows > rows;
      std::size_t experiment;
   };
   std::vector< std::pair< std::size_t, std::shared_ptr< const progress_rows > > > data;
   double t_max = 0;
   for( auto e : x.sel.experiments ) {
      auto rows = x.db.progress( e, column );
      for( double t : rows->time ) {
         t_max = std::max( t_max, t );
      }
      data.emplace_back( e, std::move( rows ) );
   }
   const std::size_t bins = 60;
   const double width = t_max > 0 ? t_max / bins : 1;
   const std::size_t groups = x.sel.groups.size(), planners = x.sel.planners.size();
   std::vector< report::detail::moments > m( groups * planners * bins );
   std::vector< std::size_t > count( groups * planners * bins, 0 ), total( groups * planners, 0 );
   std::vector< std::size_t > runs( groups * planners, 0 );
   const auto cell = [ & ]( std::size_t e, std::uint32_t r, std::size_t& g, std::size_t& p ) {
      const auto& b = ( *x.blocks )[ e ];
      const int gi = group_of( x.sel, e, b.config[ r ] );
      if( gi < 0 || pos[ b.planner[ r ] ] == SIZE_MAX ) {
         return false;
      }
      g = static_cast< std::size_t >( gi );
      p = pos[ b.planner[ r ] ];
      return true;
   };
   // One value per run and bin (the mean of its measurements there), then the mean
   // over runs with its 95 % t interval.
   for( const auto& [ e, rows ] : data ) {
      std::size_t k = 0;
      const std::size_t n = rows->run.size();
      while( k < n ) {
         std::size_t g = 0, p = 0;
         const std::uint32_t r = rows->run[ k ];
         const bool keep = cell( e, r, g, p );
         bool counted = false;
         while( k < n && rows->run[ k ] == r ) {
            const std::size_t bin = std::min( bins - 1, static_cast< std::size_t >( rows->time[ k ] / width ) );
            double sum = 0;
            std::size_t values = 0;
            while( k < n && rows->run[ k ] == r && std::min( bins - 1, static_cast< std::size_t >( rows->time[ k ] / width ) ) == bin ) {
               if( keep && !std::isnan( rows->value[ k ] ) ) {
                  sum += rows->value[ k ];
                  ++values;
               }
               ++k;
            }
            if( keep && values > 0 ) {
               const std::size_t c = ( g * planners + p ) * bins + bin;
               m[ c ].add( sum / double( values ) );
               count[ c ] += values;
               total[ g * planners + p ] += values;
               counted = true;
            }
         }
         if( keep && counted ) {
            ++runs[ g * planners + p ];
         }
      }
   }
   std::vector< panel< progress_item > > panels( groups );
   output o;
   if( x.csv ) {
      o.csv = csv_row( head( x, { "time from", "time to", "runs", "measurements", "mean " + column, "95% CI low", "95% CI high" } ) );
   }
   for( std::size_t g = 0; g < groups; ++g ) {
      panels[ g ].value = x.sel.groups[ g ];
      for( std::size_t p = 0; p < planners; ++p ) {
         if( runs[ g * planners + p ] == 0 ) {
            continue;
         }
         progress_item it;
         it.planner = planner_label( x, p );
         it.colour = x.sel.planners[ p ];
         for( std::size_t b = 0; b < bins; ++b ) {
            const auto& mm = m[ ( g * planners + p ) * bins + b ];
            const mean_interval iv = mm.interval();
            it.time.push_back( ( double( b ) + 0.5 ) * width );
            it.mean.push_back( iv.n > 0 ? iv.mean : nan );
            it.low.push_back( iv.n > 1 ? iv.mean - iv.half_width : nan );
            it.high.push_back( iv.n > 1 ? iv.mean + iv.half_width : nan );
            it.measurements.push_back( count[ ( g * planners + p ) * bins + b ] );
            if( x.csv && iv.n > 0 ) {
               o.csv += csv_row( lead( x, g, p, { format_exact( double( b ) * width ), format_exact( double( b + 1 ) * width ), std::to_string( iv.n ), std::to_string( count[ ( g * planners + p ) * bins + b ] ), format_exact( iv.mean ), iv.n > 1 ? format_exact( iv.mean - iv.half_width ) : "", iv.n > 1 ? format_exact( iv.mean + iv.half_width ) : "" } ) );
            }
         }
         panels[ g ].items.push_back( std::move( it ) );
      }
   }
   // Individual measurements: at most 400 per planner and panel, evenly spread.
   if( points ) {
      std::vector< std::size_t > seen( groups * planners, 0 );
      for( const auto& [ e, rows ] : data ) {
         for( std::size_t k = 0; k < rows->run.size(); ++k ) {
            std::size_t g = 0, p = 0;
            if( std::isnan( rows->value[ k ] ) || !cell( e, rows->run[ k ], g, p ) ) {
               continue;
            }
            const std::size_t c = g * planners + p;
            const std::size_t stride = ( total[ c ] + 399 ) / 400;
            if( seen[ c ]++ % std::max< std::size_t >( 1, stride ) != 0 ) {
               continue;
            }
            for( auto& it : panels[ g ].items ) {
               if( it.planner == planner_label( x, p ) ) {
                  it.point_time.push_back( rows->time[ k ] );
                  it.point_value.push_back( rows->value[ k ] );
               }
            }
         }
      }
   }
   o.svg = progress_chart( x.frame, panels, axis_label( column ), width, opacity );
   return o;
}

output regression( context& x )
{
   const auto& a = require_attribute( x, default_attribute( *x.cat ) );
   x.frame.attribute = a.name;
   if( a.kind != attribute_kind::numeric && a.kind != attribute_kind::boolean ) {
      throw bad_request( "the regression plot needs a numeric or boolean attribute; " + a.name + " is " + kind_name( a.kind ) );
   }
   const auto col = x.db.column( a.name );
   std::set< std::string > present_versions;
   const std::size_t groups = x.sel.groups.size(), planners = x.sel.planners.size();
   std::map< std::string, std::vector< std::vector< double > > > values;   // version -> [g * planners + p]
   for_each_run( x, [ & ]( std::size_t e, std::size_t r, std::size_t g, std::size_t p ) {
      const auto& v = x.cat->experiments[ e ].version;
      auto& slot = values[ v ];
      if( slot.empty() ) {
         slot.resize( groups * planners );
      }
      const double value = ( *col )[ e ][ r ];
      if( !std::isnan( value ) ) {
         slot[ g * planners + p ].push_back( value );
      }
   } );
   std::vector< std::string > versions;
   for( const auto& [ v, slot ] : values ) {
      versions.push_back( v );
   }
   std::sort( versions.begin(), versions.end(), version_less );
   output o;
   if( x.csv ) {
      o.csv = csv_row( head( x, { "version", "runs with a value", "mean " + a.name, "95% CI low", "95% CI high" } ) );
   }
   std::vector< panel< regression_item > > panels( groups );
   for( std::size_t g = 0; g < groups; ++g ) {
      panels[ g ].value = x.sel.groups[ g ];
      for( std::size_t p = 0; p < planners; ++p ) {
         for( const auto& v : versions ) {
            const auto& vals = values[ v ][ g * planners + p ];
            if( vals.empty() ) {
               continue;
            }
            const mean_interval iv = report::detail::mean_with_interval( vals );
            panels[ g ].items.push_back( regression_item{ planner_label( x, p ), x.sel.planners[ p ], v, iv } );
            if( x.csv ) {
               const bool ci = std::isfinite( iv.half_width );
               o.csv += csv_row( lead( x, g, p, { v, std::to_string( iv.n ), format_exact( iv.mean ), ci ? format_exact( iv.mean - iv.half_width ) : "", ci ? format_exact( iv.mean + iv.half_width ) : "" } ) );
            }
         }
      }
   }
   o.svg = regression_chart( x.frame, panels, versions, axis_label( a.name ), a.kind == attribute_kind::boolean );
   return o;
}

// Tables: a header and rows of text cells, written as HTML, JSON or CSV.
struct table {
   std::vector< std::string > header;
   std::vector< std::vector< std::string > > rows;
   std::string caption;
};

table missing( context& x )
{
   const auto& a = require_attribute( x, default_attribute( *x.cat ) );
   const grid g = gather( x, a.name );
   table t;
   t.caption = "runs with and without a value of " + a.name;
   t.header = head( x, { "runs", "with a value", "missing" } );
   for( std::size_t gi = 0; gi < g.size(); ++gi ) {
      for( auto p : present( g ) ) {
         const auto& c = g[ gi ][ p ];
         t.rows.push_back( lead( x, gi, p, { std::to_string( c.runs ), std::to_string( c.values.size() ), std::to_string( c.runs - c.values.size() ) } ) );
      }
   }
   return t;
}

table summary( context& x )
{
   table t;
   t.caption = "summary";
   const auto* solved = x.cat->find_attribute( "solved" ) ? x.cat->find_attribute( "solved" ) : x.cat->find_attribute( "success" );
   std::vector< std::string > numeric;
   for( const char* n : { "time", "total_time", "solution_length", "simplified_solution_length" } ) {
      if( x.cat->find_attribute( n ) != nullptr && !( std::string( n ) == "total_time" && x.cat->find_attribute( "time" ) ) ) {
         numeric.push_back( n );
      }
   }
   std::vector< std::string > rest = { "runs" };
   if( solved != nullptr ) {
      rest.push_back( "solved %" );
   }
   for( const auto& n : numeric ) {
      rest.push_back( n + " n" );
      rest.push_back( n + " median" );
      rest.push_back( n + " q1" );
      rest.push_back( n + " q3" );
   }
   t.header = head( x, rest );
   std::vector< grid > grids;
   grid sg;
   if( solved != nullptr ) {
      sg = gather( x, solved->name );
   }
   for( const auto& n : numeric ) {
      grids.push_back( gather( x, n ) );
   }
   const grid& base = solved != nullptr ? sg : grids.empty() ? sg : grids.front();
   if( base.empty() ) {
      return t;
   }
   for( std::size_t gi = 0; gi < base.size(); ++gi ) {
      for( auto p : present( base ) ) {
         std::vector< std::string > cells = { std::to_string( base[ gi ][ p ].runs ) };
         if( solved != nullptr ) {
            const auto& c = sg[ gi ][ p ];
            const auto trues = std::count_if( c.values.begin(), c.values.end(), []( double v ) { return v != 0; } );
            cells.push_back( c.runs ? report::detail::format_number( 100.0 * double( trues ) / double( c.runs ), 4 ) : "" );
         }
         for( auto& gr : grids ) {
            auto values = gr[ gi ][ p ].values;
            const box_summary s = report::detail::summarise( values );
            cells.push_back( std::to_string( s.n ) );
            for( double v : { s.median, s.q1, s.q3 } ) {
               cells.push_back( s.n ? report::detail::format_number( v, 5 ) : "" );
            }
         }
         t.rows.push_back( lead( x, gi, p, cells ) );
      }
   }
   return t;
}

// baseline=version:1.5.2 or baseline=<experiment column>:<value>.
compare::selection side( const context& x, const std::string& key )
{
   const std::string text = x.params.count( key ) ? x.params.at( key ) : std::string();
   const auto colon = text.find( ':' );
   if( colon == std::string::npos || colon == 0 ) {
      throw bad_request( key + " must be version:VALUE or PARAMETER:VALUE (an experiments column), not \"" + text + "\"" );
   }
   compare::selection s;
   s.where.emplace_back( text.substr( 0, colon ), text.substr( colon + 1 ) );
   return s;
}

// The comparison of the whole database (what `benchlog compare DB --baseline ...
// --candidate ...` computes: the family of tests and its correction span every
// experiment), computed once per pair and kept with the caches; the page shows the
// rows of the problem and the chosen planners.
table compare_table( context& x, std::string& json )
{
   if( x.db.postgresql() ) {
      throw bad_request( "the comparison reads SQLite databases only: export the PostgreSQL database with benchlog export first" );
   }
   const compare::input baseline{ x.db.target(), side( x, "baseline" ), x.params.at( "baseline" ) };
   const compare::input candidate{ x.db.target(), side( x, "candidate" ), x.params.at( "candidate" ) };
   const compare::options o;
   const auto whole = std::static_pointer_cast< const compare::result >( x.db.memo( "compare\n" + baseline.label + "\n" + candidate.label, [ & ] {
      try {
         return std::static_pointer_cast< const void >( std::make_shared< const compare::result >( compare::compare( baseline, candidate, o ) ) );
      }
      catch( const compare::compare_error& e ) {
         throw bad_request( e.what() );
      }
   } ) );
   compare::result r = *whole;
   const std::string experiment = x.cat->experiments[ x.sel.prob->experiments.front() ].name;
   std::set< std::string > planners;
   for( auto p : x.sel.planners ) {
      planners.insert( x.cat->planners[ p ].label );
   }
   r.groups.clear();
   r.tests = r.regressions = r.improvements = 0;
   for( const auto& g : whole->groups ) {
      // compare labels experiments of one name that differ (limits, parameters) "name (...)".
      const bool same = g.experiment == experiment || g.experiment.rfind( experiment + " (", 0 ) == 0;
      if( !same || ( planners.count( g.baseline_planner ) == 0 && planners.count( g.candidate_planner ) == 0 ) ) {
         continue;
      }
      for( const auto& a : g.attributes ) {
         r.tests += a.in_family ? 1 : 0;
         r.regressions += a.outcome == compare::verdict::regression ? 1 : 0;
         r.improvements += a.outcome == compare::verdict::improvement ? 1 : 0;
      }
      r.groups.push_back( g );
   }
   std::ostringstream js;
   compare::write_json( r, js );
   json = js.str();
   table t;
   t.caption = compare::summary_text( r );
   t.header = compare::table_header();
   t.header.insert( t.header.begin(), "group" );
   for( const auto& g : r.groups ) {
      for( auto row : compare::table_cells( g, o.power ) ) {
         row.insert( row.begin(), compare::group_title( g ) );
         t.rows.push_back( std::move( row ) );
      }
   }
   return t;
}

std::string table_html( const table& t )
{
   using report::detail::escape;
   std::string out = "<table class=\"data\"><caption>" + escape( t.caption ) + "</caption><thead><tr>";
   for( const auto& h : t.header ) {
      out += "<th>" + escape( h ) + "</th>";
   }
   out += "</tr></thead><tbody>";
   for( const auto& r : t.rows ) {
      out += "<tr>";
      for( const auto& c : r ) {
         out += "<td>" + escape( c ) + "</td>";
      }
      out += "</tr>";
   }
   return out + "</tbody></table>\n";
}

std::string table_json( const table& t )
{
   nlohmann::json j;
   j[ "caption" ] = t.caption;
   j[ "header" ] = t.header;
   j[ "rows" ] = t.rows;
   return j.dump( -1, ' ', false, nlohmann::json::error_handler_t::replace );
}

std::string table_csv( const table& t )
{
   std::string out = csv_row( t.header );
   for( const auto& r : t.rows ) {
      out += csv_row( r );
   }
   return out;
}

}  // namespace

namespace {

document render_uncached( store& db, const parameters& p, const std::string& kind, const std::string& format );

}  // namespace

// Answers are kept per (kind, format, state): the data of an SQLite file never
// changes, and a PostgreSQL change drops them with the other caches.
document render( store& db, const parameters& p, const std::string& kind, const std::string& format )
{
   db.refresh();
   std::string key = kind + "." + format;
   for( const auto& [ k, v ] : p ) {
      if( k != "download" && k != "db" ) {
         key += "\n" + k + "=" + v;
      }
   }
   if( const auto kept = db.find_answer( key ) ) {
      return *std::static_pointer_cast< const document >( kept );
   }
   auto d = std::make_shared< const document >( render_uncached( db, p, kind, format ) );
   db.keep_answer( key, d, d->body.size() );
   return *d;
}

namespace {

document render_uncached( store& db, const parameters& p, const std::string& kind, const std::string& format )
{
   static const std::vector< std::string > plots = { "performance", "cdf", "simplification", "progress", "regression" };
   static const std::vector< std::string > tables = { "missing", "summary", "compare" };
   const bool is_plot = std::find( plots.begin(), plots.end(), kind ) != plots.end();
   const bool is_table = std::find( tables.begin(), tables.end(), kind ) != tables.end();
   if( !is_plot && !is_table ) {
      throw bad_request( "no plot kind \"" + kind + "\"; the kinds are performance, cdf, simplification, progress, regression, missing, summary, compare" );
   }
   const std::vector< std::string > formats = is_plot ? std::vector< std::string >{ "svg", "pdf", "png", "csv" } : std::vector< std::string >{ "html", "json", "csv" };
   if( std::find( formats.begin(), formats.end(), format ) == formats.end() ) {
      throw bad_request( "no format \"" + format + "\" for " + kind + "; its formats are " + [ & ] {
         std::string s;
         for( const auto& f : formats ) {
            s += ( s.empty() ? "" : ", " ) + f;
         }
         return s;
      }() );
   }
   db.refresh();
   context x{ db, db.get_catalog(), {}, nullptr, format == "csv", {}, p };
   x.sel = select( *x.cat, p, kind == "regression" );
   x.blocks = db.runs();
   // Size: inches and points; the drawing is laid out at 12 px text and scaled.
   const double width_in = get_number( p, "width", 8.75, 1, 40 );
   const double height_in = get_number( p, "height", 5.5, 1, 40 );
   const double font_pt = get_number( p, "font", 12, 4, 48 );
   x.frame.kind = kind;
   x.frame.width = width_in * 72 * 12 / font_pt;
   x.frame.height = height_in * 72 * 12 / font_pt;
   x.frame.log = get_flag( p, "log", false );
   for( auto pl : x.sel.planners ) {
      x.frame.planners += ( x.frame.planners.empty() ? "" : "," ) + x.cat->planners[ pl ].label;
   }
   document d;
   d.filename = kind + "." + format;
   if( is_table ) {
      std::string json;
      const table t = kind == "missing" ? missing( x ) : kind == "summary" ? summary( x ) : compare_table( x, json );
      if( format == "html" ) {
         d.content_type = "text/html; charset=utf-8";
         d.body = table_html( t );
      }
      else if( format == "json" ) {
         d.content_type = "application/json";
         d.body = kind == "compare" ? json : table_json( t );
      }
      else {
         d.content_type = "text/csv; charset=utf-8";
         d.body = table_csv( t );
      }
      return d;
   }
   output o;
   if( x.sel.experiments.empty() ) {
      o.svg = empty_chart( x.frame, "no experiments match the selection" );
      o.csv = "";
   }
   else if( kind == "performance" ) {
      o = performance( x );
   }
   else if( kind == "cdf" ) {
      o = cdf( x );
   }
   else if( kind == "simplification" ) {
      o = simplification( x );
   }
   else if( kind == "progress" ) {
      o = progress( x );
   }
   else {
      o = regression( x );
   }
   if( format == "csv" ) {
      d.content_type = "text/csv; charset=utf-8";
      d.body = std::move( o.csv );
   }
   else if( format == "svg" ) {
      d.content_type = "image/svg+xml";
      d.body = std::move( o.svg );
   }
   else if( format == "pdf" ) {
      d.content_type = "application/pdf";
      d.body = svg_to_pdf( o.svg, width_in * 72, height_in * 72 );
   }
   else {
      d.content_type = "image/png";
      d.body = svg_to_png( o.svg, width_in * 150, height_in * 150 );
   }
   return d;
}

}  // namespace

}  // namespace benchlog::serve::detail
