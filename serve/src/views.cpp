#include "views.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "charts.hpp"
#include "statistics.hpp"
#include "text.hpp"

namespace benchlog::serve::detail {

using report::detail::format_exact;

namespace {

constexpr double nan = std::numeric_limits< double >::quiet_NaN();

std::string join( const std::vector< std::string >& items, const std::string& sep = ", " )
{
   std::string out;
   for( const auto& i : items ) {
      out += ( out.empty() ? "" : sep ) + i;
   }
   return out;
}

std::vector< std::string > split( const std::string& s, char sep )
{
   std::vector< std::string > out;
   std::size_t start = 0;
   while( start <= s.size() ) {
      const auto end = std::min( s.find( sep, start ), s.size() );
      if( end > start ) {
         out.push_back( s.substr( start, end - start ) );
      }
      start = end + 1;
   }
   return out;
}

std::string get( const parameters& p, const std::string& key, const std::string& fallback = {} )
{
   const auto it = p.find( key );
   return it == p.end() ? fallback : it->second;
}

// Values are matched as text, or as numbers within 1e-7 (Planner Arena's is_close).
bool same_value( const std::string& a, const std::string& b )
{
   if( a == b ) {
      return true;
   }
   char* ea = nullptr;
   char* eb = nullptr;
   const double x = std::strtod( a.c_str(), &ea );
   const double y = std::strtod( b.c_str(), &eb );
   if( a.empty() || b.empty() || *ea != '\0' || *eb != '\0' ) {
      return false;
   }
   return std::abs( x - y ) <= 1e-7 + 1e-7 * std::max( std::abs( x ), std::abs( y ) );
}

std::vector< std::string > sorted_values( const std::set< std::string >& values )
{
   std::vector< std::string > out( values.begin(), values.end() );
   std::sort( out.begin(), out.end(), version_less );
   return out;
}

std::string list_for_message( const std::vector< std::string >& values )
{
   std::vector< std::string > shown;
   for( std::size_t i = 0; i < values.size() && i < 50; ++i ) {
      shown.push_back( "\"" + values[ i ] + "\"" );
   }
   return join( shown ) + ( values.size() > 50 ? ", ... (" + std::to_string( values.size() ) + " in all)" : "" );
}

}  // namespace

selection select( const catalog& c, const parameters& p, bool all_versions )
{
   selection s;
   if( c.problems.empty() ) {
      throw bad_request( "the database has no experiments" );
   }
   const std::string problem = get( p, "problem" );
   s.prob = problem.empty() ? &c.problems.front() : c.find_problem( problem );
   if( s.prob == nullptr ) {
      std::vector< std::string > labels;
      for( const auto& pr : c.problems ) {
         labels.push_back( pr.label );
      }
      throw bad_request( "no problem \"" + problem + "\"; the problems are " + list_for_message( labels ) );
   }
   // Versions.
   std::set< std::string > versions;
   for( auto e : s.prob->experiments ) {
      versions.insert( c.experiments[ e ].version );
   }
   const auto ordered = sorted_values( versions );
   std::set< std::string > chosen;
   if( all_versions ) {
      const std::string list = get( p, "versions" );
      for( const auto& v : split( list, ',' ) ) {
         if( versions.count( v ) == 0 ) {
            throw bad_request( "no version \"" + v + "\" in problem \"" + s.prob->label + "\"; its versions are " + list_for_message( ordered ) );
         }
         chosen.insert( v );
      }
      if( chosen.empty() ) {
         chosen = versions;
      }
   }
   else {
      s.version = get( p, "version", ordered.back() );
      if( versions.count( s.version ) == 0 ) {
         throw bad_request( "no version \"" + s.version + "\" in problem \"" + s.prob->label + "\"; its versions are " + list_for_message( ordered ) );
      }
      chosen.insert( s.version );
   }
   // Experiment parameters.
   std::vector< std::size_t > experiments;
   for( auto e : s.prob->experiments ) {
      if( chosen.count( c.experiments[ e ].version ) != 0 ) {
         experiments.push_back( e );
      }
   }
   for( std::size_t k = 0; k < c.parameter_columns.size(); ++k ) {
      const std::string& name = c.parameter_columns[ k ];
      const std::string key = "e." + name;
      const std::string want = get( p, key, "*aggregate" );
      std::set< std::string > values;
      for( auto e : experiments ) {
         if( c.experiments[ e ].parameters[ k ] ) {
            values.insert( *c.experiments[ e ].parameters[ k ] );
         }
      }
      if( want == "*aggregate" ) {
         continue;
      }
      if( want == "*separate" ) {
         s.separate.push_back( key );
         for( auto e : experiments ) {
            const auto& v = c.experiments[ e ].parameters[ k ];
            auto& g = s.experiment_group[ e ];
            g += ( g.empty() ? "" : ", " ) + name + "=" + ( v ? *v : "(none)" );
         }
         continue;
      }
      if( std::none_of( values.begin(), values.end(), [ & ]( const std::string& v ) { return same_value( v, want ); } ) ) {
         throw bad_request( "no value \"" + want + "\" of experiment parameter " + name + "; its values are " + list_for_message( sorted_values( values ) ) + ", \"*aggregate\" and \"*separate\"" );
      }
      std::vector< std::size_t > kept;
      for( auto e : experiments ) {
         const auto& v = c.experiments[ e ].parameters[ k ];
         if( v && same_value( *v, want ) ) {
            kept.push_back( e );
         }
      }
      experiments = std::move( kept );
   }
   s.experiments = std::move( experiments );
   // Planners.
   s.planner_selected.assign( c.planners.size(), false );
   const auto it = p.find( "planners" );
   if( it == p.end() ) {
      s.planner_selected.assign( c.planners.size(), true );
   }
   else {
      for( const auto& label : split( it->second, ',' ) ) {
         const auto f = std::find_if( c.planners.begin(), c.planners.end(), [ & ]( const planner_row& r ) { return r.label == label; } );
         if( f == c.planners.end() ) {
            std::vector< std::string > labels;
            for( const auto& r : c.planners ) {
               labels.push_back( r.label );
            }
            throw bad_request( "no planner \"" + label + "\"; the planners are " + list_for_message( labels ) );
         }
         s.planner_selected[ static_cast< std::size_t >( f - c.planners.begin() ) ] = true;
      }
   }
   for( std::size_t i = 0; i < c.planners.size(); ++i ) {
      if( s.planner_selected[ i ] ) {
         s.planners.push_back( i );
      }
   }
   // Planner parameters: a filter keeps the configurations with that value (and
   // those of planners without the parameter).
   s.config_selected.assign( c.configs.size(), true );
   s.config_group.assign( c.configs.size(), std::string() );
   for( const auto& name : c.planner_parameters ) {
      const std::string key = "p." + name;
      const std::string want = get( p, key, "*aggregate" );
      if( want == "*aggregate" ) {
         continue;
      }
      std::set< std::string > values;
      for( const auto& cfg : c.configs ) {
         const auto v = cfg.settings->find( name );
         if( v != cfg.settings->end() ) {
            values.insert( v->second );
         }
      }
      if( want == "*separate" ) {
         s.separate.push_back( key );
         for( std::size_t k = 0; k < c.configs.size(); ++k ) {
            const auto v = c.configs[ k ].settings->find( name );
            auto& g = s.config_group[ k ];
            g += ( g.empty() ? "" : ", " ) + name + "=" + ( v == c.configs[ k ].settings->end() ? "(none)" : v->second );
         }
         continue;
      }
      if( std::none_of( values.begin(), values.end(), [ & ]( const std::string& v ) { return same_value( v, want ); } ) ) {
         throw bad_request( "no value \"" + want + "\" of planner parameter " + name + "; its values are " + list_for_message( sorted_values( values ) ) + ", \"*aggregate\" and \"*separate\"" );
      }
      for( std::size_t k = 0; k < c.configs.size(); ++k ) {
         const auto v = c.configs[ k ].settings->find( name );
         if( v != c.configs[ k ].settings->end() && !same_value( v->second, want ) ) {
            s.config_selected[ k ] = false;
         }
      }
   }
   for( std::size_t k = 0; k < c.configs.size(); ++k ) {
      if( !s.planner_selected[ c.configs[ k ].planner ] ) {
         s.config_selected[ k ] = false;
      }
   }
   // Panels.
   std::set< std::string > groups;
   for( auto e : s.experiments ) {
      for( std::size_t k = 0; k < c.configs.size(); ++k ) {
         if( s.config_selected[ k ] ) {
            const auto& a = s.experiment_group[ e ];
            const auto& b = s.config_group[ k ];
            groups.insert( a.empty() || b.empty() ? a + b : a + ", " + b );
         }
      }
   }
   s.groups = sorted_values( groups );
   if( s.groups.empty() ) {
      s.groups.push_back( "" );
   }
   s.attribute = get( p, "attribute" );
   return s;
}

int group_of( const selection& s, std::size_t experiment, std::uint32_t config )
{
   if( config >= s.config_selected.size() || !s.config_selected[ config ] ) {
      return -1;
   }
   if( s.groups.size() == 1 ) {
      return 0;
   }
   const auto e = s.experiment_group.find( experiment );
   const std::string& a = e == s.experiment_group.end() ? std::string() : e->second;
   const std::string& b = s.config_group[ config ];
   const std::string label = a.empty() || b.empty() ? a + b : a + ", " + b;
   const auto it = std::lower_bound( s.groups.begin(), s.groups.end(), label, version_less );
   return it != s.groups.end() && *it == label ? static_cast< int >( it - s.groups.begin() ) : -1;
}

}  // namespace benchlog::serve::detail
