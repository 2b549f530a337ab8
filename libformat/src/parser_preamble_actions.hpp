// The parser's actions for the preamble: the experiment, its properties, the
// setup and CPU blocks, the limits and the enums, up to the planner count, which
// hands the whole preamble to the handler.
#pragma once

#include <string>
#include <string_view>
#include <utility>

#include "parser_state.hpp"

namespace benchlog::detail {

namespace {

template<>
struct action< g::version >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      const std::string_view line = line_of( in );
      const std::size_t at = line.find( " version" );
      s.pre.library = text_line{ std::string( line.substr( 0, at ) ), position_of( in ) };
      std::string_view rest = line.substr( at + 8 );
      if( !rest.empty() ) {
         s.pre.version = text_line{ std::string( rest.substr( 1 ) ), position_of( in ) };
      }
   }
};

template<>
struct action< g::metadata_line >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.metadata.push_back( metadata_line{ std::string( line_of( in ) ), position_of( in ) } );
   }
};

template<>
struct action< g::experiment >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.experiment = after_keyword( in, 10 );
   }
};

template<>
struct action< g::exp_property_count >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.experiment_property_count = count_of( in );
   }
};

template<>
struct action< g::exp_property >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      const std::string_view line = line_of( in );
      const std::size_t eq = line.find( " = " );
      const std::string_view key = line.substr( 0, eq );
      experiment_property p;
      // The reference reader takes the last word of the key as the type.
      const std::size_t space = key.rfind( ' ' );
      if( space == std::string_view::npos || space + 1 == key.size() ) {
         p.name = std::string( key );
      }
      else {
         p.name = std::string( key.substr( 0, space ) );
         p.type = std::string( key.substr( space + 1 ) );
      }
      p.value = std::string( line.substr( eq + 3 ) );
      p.pos = position_of( in );
      enforce( s.pre.experiment_properties.size() < s.options.max.max_experiment_properties, in, "number of experiment properties", s.options.max.max_experiment_properties );
      s.pre.experiment_properties.push_back( std::move( p ) );
   }
};

template<>
struct action< g::hostname >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.hostname = after_keyword( in, 10 );
   }
};

template<>
struct action< g::date >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.date = after_keyword( in, 11 );
   }
};

template<>
struct action< g::goal_name >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.goal_name = after_keyword( in, 9 );
   }
};

template<>
struct action< g::start_name >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.start_name = after_keyword( in, 10 );
   }
};

template<>
struct action< g::block_open >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.block_open = position_of( in );
   }
};

template<>
struct action< g::block_text >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.block = multi_line_block{ in.string(), s.block_open };
   }
};

template<>
struct action< g::setup >
{
   template< typename ActionInput >
   static void apply( const ActionInput& /*in*/, parse_state& s )
   {
      s.pre.setup = std::move( s.block );
      s.block.reset();
   }
};

template<>
struct action< g::cpuinfo >
{
   template< typename ActionInput >
   static void apply( const ActionInput& /*in*/, parse_state& s )
   {
      s.pre.cpuinfo = std::move( s.block );
      s.block.reset();
   }
};

template<>
struct action< g::random_seed >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.seed = leading_token( in );
   }
};

template<>
struct action< g::time_limit >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.time_limit = leading_token( in );
   }
};

template<>
struct action< g::memory_limit >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.memory_limit = leading_token( in );
   }
};

template<>
struct action< g::num_runs >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.run_count = leading_token( in );
   }
};

template<>
struct action< g::total_time >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.total_time = leading_token( in );
   }
};

template<>
struct action< g::num_enums >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.enum_count = count_of( in );
   }
};

template<>
struct action< g::enum_ >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      const std::string_view line = line_of( in );
      enum_decl e;
      std::size_t bar = line.find( '|' );
      e.name = std::string( line.substr( 0, bar ) );
      while( bar != std::string_view::npos ) {
         const std::size_t next = line.find( '|', bar + 1 );
         e.values.emplace_back( line.substr( bar + 1, next == std::string_view::npos ? std::string_view::npos : next - bar - 1 ) );
         bar = next;
      }
      e.pos = position_of( in );
      enforce( e.values.size() <= s.options.max.max_enum_values, in, "number of enum values", s.options.max.max_enum_values );
      s.pre.enums.push_back( std::move( e ) );
   }
};

template<>
struct action< g::num_planners >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.pre.planner_count = count_of( in );
      s.out.on_preamble( s.pre, s.options.force_dialect.value_or( detect_dialect( s.pre ) ) );
      s.where = section::after_planner;
   }
};

}  // namespace

}  // namespace benchlog::detail
