// The parser's actions for a planner's headers: its name, common properties and
// run properties, and the progress properties after its runs; each header ends
// with its row count, which hands it to the handler.
#pragma once

#include <string>
#include <string_view>

#include "parser_state.hpp"

namespace benchlog::detail {

namespace {

template<>
struct action< g::planner_name >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      enforce( ++s.planners < s.options.max.max_planners + 1, in, "number of planners", s.options.max.max_planners );
      enforce_line_length( line_of( in ), in, s );
      s.planner = planner_header{};
      s.planner.name = text_line{ std::string( line_of( in ) ), position_of( in ) };
      s.where = section::planner_header;
   }
};

template<>
struct action< g::num_common_properties >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.planner.common_count = count_of( in );
   }
};

template<>
struct action< g::planner_property >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      const std::string_view line = line_of( in );
      const std::size_t eq = line.find( " = " );
      enforce( s.planner.common.size() < s.options.max.max_properties, in, "number of common properties", s.options.max.max_properties );
      s.planner.common.push_back( common_property{ std::string( line.substr( 0, eq ) ), std::string( line.substr( eq + 3 ) ), position_of( in ) } );
   }
};

template<>
struct action< g::num_run_properties >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.planner.property_count = count_of( in );
   }
};

// "name words TYPE": the last word is the type when there is more than one.
template< typename ActionInput >
property_decl property_of( const ActionInput& in )
{
   const std::string_view line = line_of( in );
   const std::size_t space = line.rfind( ' ' );
   // No type word after a final space: the whole line is an (untyped) name.
   if( space == std::string_view::npos || space + 1 == line.size() ) {
      return property_decl{ std::string( line ), std::string(), position_of( in ) };
   }
   return property_decl{ std::string( line.substr( 0, space ) ), std::string( line.substr( space + 1 ) ), position_of( in ) };
}

template<>
struct action< g::property >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      enforce( s.planner.properties.size() < s.options.max.max_properties, in, "number of run properties", s.options.max.max_properties );
      s.planner.properties.push_back( property_of( in ) );
   }
};

template<>
struct action< g::num_run_measurements >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.planner.run_count = count_of( in );
      s.out.on_planner_begin( s.planner );
      s.where = section::runs;
      s.row_index = 0;
   }
};

template<>
struct action< g::num_progress_properties >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.progress = progress_header{};
      s.progress.property_count = count_of( in );
      s.where = section::progress_header;
   }
};

template<>
struct action< g::progress_property >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      enforce( s.progress.properties.size() < s.options.max.max_properties, in, "number of progress properties", s.options.max.max_properties );
      s.progress.properties.push_back( property_of( in ) );
   }
};

template<>
struct action< g::num_progress_runs >
{
   template< typename ActionInput >
   static void apply( const ActionInput& in, parse_state& s )
   {
      s.progress.run_count = count_of( in );
      s.out.on_progress_begin( s.progress );
      s.where = section::progress_runs;
      s.row_index = 0;
   }
};

}  // namespace

}  // namespace benchlog::detail
