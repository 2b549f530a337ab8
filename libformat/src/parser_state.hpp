// What the streaming parser's actions share: the state of the log being read,
// the helpers that read a matched line, and the action that does nothing. The
// actions are in parser_*_actions.hpp, one header per section of the log. Only
// parser.cpp includes these headers (PEGTL stays out of the public ones), and what
// they define keeps internal linkage, as it had inside parser.cpp: GCC inlines the
// actions into the one parse then (2.6 % more instructions on a large log otherwise).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <tao/pegtl.hpp>

#include "benchlog/parser.hpp"
#include "grammar.hpp"
#include "text.hpp"

namespace benchlog::detail {

namespace {

namespace pegtl = tao::pegtl;
namespace g = grammar;

enum class section { preamble, planner_header, runs, progress_header, progress_runs, after_planner };

struct parse_state {
   handler& out;
   const parse_options& options;
   std::string_view input;

   preamble pre;
   planner_header planner;
   progress_header progress;
   std::optional< multi_line_block > block;   // the last multi-line block read
   position block_open;

   section where = section::preamble;
   std::size_t planners = 0;
   std::size_t row_index = 0;
   std::vector< std::string_view > cells;
   std::vector< std::vector< std::string_view > > samples;
   std::size_t sample_count = 0;

   bool split_rows = true;   // false when no handler reads the cells (handler::wants_cells)

   parse_state( handler& h, const parse_options& o, std::string_view in ) : out( h ), options( o ), input( in ), split_rows( h.wants_cells() ) {}
};

// From the input's iterator: in.position() would copy the source name (a heap
// allocation per row for a long path).
template< typename ActionInput >
position position_of( const ActionInput& in )
{
   const auto& i = in.iterator();
   return position{ i.line, i.column, i.byte };
}

// The line matched by a line rule, without its line end.
template< typename ActionInput >
std::string_view line_of( const ActionInput& in )
{
   return detail::chomp( in.string_view() );
}

// The text after a keyword ("Running on" + " " + host); the single separating space is dropped.
template< typename ActionInput >
text_line after_keyword( const ActionInput& in, std::size_t keyword_length )
{
   std::string_view rest = line_of( in ).substr( keyword_length );
   if( !rest.empty() && rest.front() == ' ' ) {
      rest.remove_prefix( 1 );
   }
   return text_line{ std::string( rest ), position_of( in ) };
}

// "<count> <words>" as in "23 properties for each run".
template< typename ActionInput >
count_line count_of( const ActionInput& in )
{
   const std::string_view line = line_of( in );
   const std::size_t space = line.find( ' ' );
   return count_line{ std::string( line.substr( 0, space ) ), std::string( space == std::string_view::npos ? std::string_view() : line.substr( space + 1 ) ), position_of( in ) };
}

// "<value> <words>" as in "0.1 seconds per run".
template< typename ActionInput >
text_line leading_token( const ActionInput& in )
{
   const std::string_view line = line_of( in );
   return text_line{ std::string( line.substr( 0, line.find( ' ' ) ) ), position_of( in ) };
}

// Limits against hostile input: a parse error (E117) at the offending line.
template< typename ActionInput >
void enforce( bool within, const ActionInput& in, const char* what, std::uint64_t limit )
{
   if( !within ) {
      throw pegtl::parse_error( fmt::format( "E117 {} exceeds the limit of {}", what, limit ), in.position() );
   }
}

template< typename ActionInput >
void enforce_line_length( std::string_view line, const ActionInput& in, const parse_state& s )
{
   enforce( line.size() <= s.options.max.max_line_length, in, "line length", s.options.max.max_line_length );
}

template< typename Rule >
struct action : pegtl::nothing< Rule >
{};

}  // namespace

}  // namespace benchlog::detail
