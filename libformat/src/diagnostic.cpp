#include "benchlog/diagnostic.hpp"

#include <algorithm>
#include <iterator>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace benchlog {

namespace {

using s = severity;
using i = impact;

// The catalogue: spec/errors.md documents the same table, one section per code.
const std::vector< code_info > table = {
   { code::io_error, "E001", s::error, i::invalid, "the input cannot be read", "check the path and permissions" },
   { code::empty_input, "E002", s::error, i::invalid, "the input is empty", "write the log completely before reading it" },
   { code::binary_input, "E003", s::error, i::invalid, "the input is not a text log but binary data (an SQLite database, a compressed file, ...)", "give the log itself: `benchlog info` describes a database, a compressed log must be decompressed first" },

   { code::expected_experiment, "E101", s::error, i::invalid, "the 'Experiment <name>' line is missing", "start the log with 'Experiment <name>' (after an optional version line)" },
   { code::expected_hostname, "E102", s::error, i::invalid, "the 'Running on <host>' line is missing", "write 'Running on <host>' after the experiment properties" },
   { code::expected_date, "E103", s::error, i::invalid, "the 'Starting at <date>' line is missing", "write 'Starting at <YYYY-MM-DD HH:MM:SS>' after the host line" },
   { code::unterminated_block, "E104", s::error, i::invalid, "a '<<<|' block is never closed", "end the setup or cpuinfo text with a line '|>>>'" },
   { code::bad_block_opening, "E105", s::error, i::invalid, "text follows '<<<|' on its line", "put '<<<|' alone on its line" },
   { code::expected_time_limit, "E106", s::error, i::invalid, "the '<t> seconds per run' line is missing", "write the time limit as '<seconds> seconds per run'" },
   { code::expected_total_time, "E107", s::error, i::invalid, "the '<t> seconds spent to collect the data' line is missing", "write '<seconds> seconds spent to collect the data' before the enums" },
   { code::expected_planner_count, "E108", s::error, i::invalid, "the '<n> planners' line is missing", "write '<n> planners' before the first planner" },
   { code::expected_common_count, "E109", s::error, i::invalid, "a planner name is not followed by '<n> common properties'", "write '<n> common properties' after each planner name" },
   { code::expected_property_count, "E110", s::error, i::invalid, "the '<n> properties for each run' line is missing", "list planner parameters as '<name> = <value>', then '<n> properties for each run'" },
   { code::expected_run_count, "E111", s::error, i::invalid, "the '<n> runs' line is missing", "write '<n> runs' after the run properties (property lines contain no ';')" },
   { code::expected_planner_end, "E112", s::error, i::invalid, "a planner block does not end with '.'", "end every planner block with a line '.'; a truncated log must be written again" },
   { code::expected_progress_count, "E113", s::error, i::invalid, "the progress section lacks its '<n> runs' line", "write '<n> runs' after the progress properties" },
   { code::bad_experiment_property, "E114", s::error, i::invalid, "an experiment property is not '<name> <TYPE> = <value>'", "write experiment properties as '<name> <TYPE> = <value>'" },
   { code::bad_enum, "E115", s::error, i::invalid, "an enum line is not '<name>|<value>|...'", "write each enum as '<name>|<description 0>|<description 1>|...'" },
   { code::trailing_content, "E116", s::error, i::invalid, "content follows the last planner block", "remove what follows the last '.' line" },
   { code::limit_exceeded, "E117", s::error, i::invalid, "the log exceeds a limit against hostile input (spec/format.md, Limits)", "split the log, or raise the limit with the matching option if the log is genuine" },

   { code::bad_count, "E201", s::error, i::invalid, "a count is not a non-negative integer", "write counts as plain decimal integers" },
   { code::experiment_property_count_mismatch, "E202", s::error, i::invalid, "the number of experiment properties differs from the declared count", "make '<n> experiment properties' match the lines that follow" },
   { code::planner_count_mismatch, "E203", s::error, i::invalid, "the number of planner blocks differs from '<n> planners'", "make '<n> planners' match the planner blocks" },
   { code::common_count_mismatch, "E204", s::error, i::invalid, "the number of planner parameters differs from '<n> common properties'", "make '<n> common properties' match the parameter lines" },
   { code::property_count_mismatch, "E205", s::error, i::invalid, "the number of run properties differs from '<n> properties for each run'", "make '<n> properties for each run' match the property lines" },
   { code::run_count_mismatch, "E206", s::error, i::invalid, "the number of run rows differs from '<n> runs'", "make '<n> runs' match the rows; a truncated log must be written again" },
   { code::cell_count_mismatch, "E207", s::error, i::invalid, "a run row has more or fewer values than there are run properties", "write one value per run property in each row, each followed by '; '" },
   { code::progress_property_count_mismatch, "E208", s::error, i::invalid, "the number of progress properties differs from the declared count", "make '<n> progress properties for each run' match the lines" },
   { code::progress_run_count_mismatch, "E209", s::error, i::invalid, "the progress rows do not match the runs", "write one progress row per run, and '<n> runs' equal to the planner's run count" },
   { code::progress_value_count_mismatch, "E210", s::error, i::invalid, "a progress sample has more or fewer values than there are progress properties", "write one value per progress property in each sample, each followed by ','" },
   { code::duplicate_property, "E211", s::error, i::invalid, "a property is declared twice for one planner", "declare each run or progress property once" },
   { code::duplicate_experiment_property, "E212", s::error, i::invalid, "an experiment property is declared twice", "declare each experiment property once" },
   { code::enum_count_mismatch, "E213", s::error, i::invalid, "the number of enum lines differs from '<n> enum type'", "make the enum count match the enum lines" },
   { code::duplicate_enum, "E215", s::error, i::invalid, "an enum is declared twice", "declare each enum once" },
   { code::column_name_collision, "E216", s::error, i::invalid, "two properties map to the same database column", "rename one of them: spaces become '_' in run columns and vanish in experiment columns" },
   { code::nul_in_name, "E217", s::error, i::invalid, "a property name contains a NUL byte", "remove the NUL byte: a column name cannot contain one (SQLite stops reading the statement there)" },
   { code::duplicate_planner, "E218", s::error, i::invalid, "two planners of one experiment have the same name but other parameters", "give each planner of an experiment its own name: a database, CSV and compare would pool the runs of both as one planner" },

   { code::not_real, "E301", s::error, i::invalid, "a REAL value is not a number", "write REAL values as decimal numbers, 'nan' or 'inf'; leave the cell empty when missing" },
   { code::not_integer, "E302", s::error, i::invalid, "an INTEGER value is not an integer", "write INTEGER values as decimal integers; leave the cell empty when missing" },
   { code::not_boolean, "E303", s::error, i::invalid, "a BOOLEAN value is not 0 or 1", "write BOOLEAN values as 0 or 1" },
   { code::enum_out_of_range, "E304", s::error, i::invalid, "an ENUM value has no description in its enum", "write ENUM values as an index into the enum line of the same name" },
   { code::bad_preamble_number, "E305", s::error, i::invalid, "a number in the header is not a number", "write limits, times and counts in the header as decimal numbers" },
   { code::bad_progress_value, "E306", s::error, i::invalid, "a progress value is not of its type", "write progress values as numbers of their declared type" },

   { code::no_trailing_separator, "W401", s::warning, i::reference, "a run row does not end with '; '", "end every row with '; ' after the last value, as OMPL does" },
   { code::setup_without_newline, "W402", s::warning, i::reference, "the text of a '<<<|' block does not end with a newline", "end the setup text with a newline so that '|>>>' starts its own line" },
   { code::untyped_experiment_property, "W403", s::warning, i::reference, "an experiment property has no type", "write '<name> <TYPE> = <value>'" },
   { code::unsafe_property_name, "W404", s::warning, i::reference, "a property name breaks the reference reader's SQL", "use names of letters, digits, spaces and '_' that start with a letter and are not SQL keywords" },
   { code::name_with_spaces, "W405", s::warning, i::reference, "a name contains spaces; the reference reader keeps its last word", "use a name without spaces" },
   { code::boolean_words, "W406", s::warning, i::planner_arena, "a BOOLEAN is written 'true'/'false'", "write BOOLEAN values as 1 or 0 (the reference stores the words as text and every success rate reads 0%)" },
   { code::nonfinite_spelling, "W407", s::warning, i::reference, "a non-finite number is spelled other than 'nan' or 'inf'", "write 'nan' or 'inf', or leave the cell empty" },
   { code::comma_decimal, "W408", s::warning, i::planner_arena, "a number uses a decimal comma", "write numbers in the C locale (OMPL 1.4.2 and later do)" },
   { code::duplicate_progress_time, "W409", s::warning, i::reference, "two progress samples of one run have the same time", "record at most one sample per instant; the database keeps the first" },
   { code::empty_version, "W410", s::warning, i::style, "the version line has an empty version (OMPL 1.5.0 to 1.5.2)", "write the library version after 'version'" },
   { code::no_version_line, "W411", s::warning, i::planner_arena, "the log has no version line", "start the log with '<library> version <x.y.z>' so that Planner Arena can tell versions apart" },
   { code::crlf_line_ends, "W412", s::warning, i::style, "the lines end with CR LF", "write LF line ends" },
   { code::no_final_newline, "W413", s::warning, i::style, "the last line has no newline", "end the log with a newline" },
   { code::unknown_type, "W414", s::warning, i::merge, "a property type is not one of BOOLEAN INTEGER REAL ENUM DOUBLE STRING TEXT INT BIGINT VARCHAR(n)", "use one of the known type words; the value is stored as text" },
   { code::moveit_legacy_dialect, "W415", s::warning, i::reference, "a legacy MoveIt log: the reference reader needs --moveit", "nothing to fix for benchlog; pass --moveit to ompl_benchmark_statistics" },
   { code::unreadable_by_reference, "W416", s::warning, i::reference, "the reference reader cannot read this log", "write the OMPL layout (setup block, seed, memory limit, no extra header lines)" },
   { code::control_character, "W417", s::warning, i::style, "a text contains control characters", "remove control characters from names and values" },
   { code::sentinel_value, "W418", s::warning, i::planner_arena, "a value is DBL_MAX (1.79769e+308), a stand-in for 'no value'", "leave the cell empty when there is no value" },
   { code::progress_without_time, "W419", s::warning, i::merge, "the progress properties do not include 'time REAL'", "declare 'time REAL' among the progress properties" },
   { code::enum_without_declaration, "W420", s::warning, i::planner_arena, "an ENUM property has no enum line of the same name", "declare the enum in the header as '<name>|<description 0>|...'" },
   { code::duplicate_common_property, "W421", s::warning, i::style, "a planner parameter is listed twice", "list each parameter once" },
   { code::untyped_run_property, "W422", s::warning, i::merge, "a run property has no type", "write '<name> <TYPE>'" },
   { code::zero_runs, "W423", s::warning, i::style, "a planner has no runs", "remove the planner or give it runs" },
   { code::seed_not_integer, "W424", s::warning, i::style, "the random seed is not an integer", "write the seed as a decimal integer" },
   { code::cr_line_ends, "W425", s::warning, i::style, "the lines end with a lone CR (classic Mac OS)", "write LF line ends" },
};

void escape_into( std::string& out, char c )
{
   const auto u = static_cast< unsigned char >( c );
   if( c == '\t' ) {
      out += "\\t";
   }
   else if( c == '\r' ) {
      out += "\\r";
   }
   else if( u < 0x20 || u == 0x7f ) {
      out += fmt::format( "\\x{:02x}", u );
   }
   else {
      out += c;
   }
}

}  // namespace

const char* severity_name( severity level ) noexcept
{
   switch( level ) {
      case severity::note:
         return "note";
      case severity::warning:
         return "warning";
      case severity::error:
         break;
   }
   return "error";
}

const code_info& info( code c ) noexcept
{
   for( const auto& entry : table ) {
      if( entry.id == c ) {
         return entry;
      }
   }
   return table.front();
}

const std::vector< code_info >& catalogue()
{
   return table;
}

std::string_view code_text( code c ) noexcept
{
   return info( c ).text;
}

std::string_view line_at( std::string_view text, std::size_t byte ) noexcept
{
   if( byte > text.size() ) {
      return {};
   }
   const std::size_t begin = ( byte == 0 ) ? 0 : text.rfind( '\n', byte - 1 );
   const std::size_t start = ( begin == std::string_view::npos || byte == 0 ) ? 0 : begin + 1;
   std::size_t end = text.find( '\n', start );
   if( end == std::string_view::npos ) {
      end = text.size();
   }
   if( end > start && text[ end - 1 ] == '\r' ) {
      --end;
   }
   constexpr std::size_t longest = 4096;   // a quoted line is for reading, not for copying
   return text.substr( start, std::min( end - start, longest ) );
}

std::string format_text( const diagnostic& d )
{
   std::string out = d.file.empty() ? std::string( "<input>" ) : d.file;
   if( d.pos.line > 0 ) {
      out += fmt::format( ":{}:{}", d.pos.line, d.pos.column );
   }
   out += fmt::format( ": {}: {} [{}]\n", severity_name( d.level ), d.message, code_text( d.id ) );
   if( d.pos.line > 0 ) {
      std::string shown;
      std::vector< std::size_t > starts;   // where each byte's escaped text starts in `shown`
      std::size_t caret = 0;
      for( std::size_t k = 0; k < d.source_line.size(); ++k ) {
         if( k + 1 == d.pos.column ) {
            caret = shown.size();
         }
         starts.push_back( shown.size() );
         escape_into( shown, d.source_line[ k ] );
      }
      if( d.pos.column > d.source_line.size() ) {
         caret = shown.size() + ( d.pos.column - 1 - d.source_line.size() );
      }
      // A long line (a binary file's NUL bytes, a row of 500 values) is shown as the
      // 200 characters around the caret, "... " and " ..." marking what is cut.
      constexpr std::size_t window = 200;
      if( shown.size() > window ) {
         const std::size_t want = caret > window / 2 ? std::min( caret - window / 2, shown.size() - window / 2 ) : 0;
         const std::size_t begin = *std::prev( std::upper_bound( starts.begin(), starts.end(), want ) );
         auto end_it = std::upper_bound( starts.begin(), starts.end(), begin + window );
         const std::size_t end = end_it == starts.end() ? shown.size() : *std::prev( end_it );
         std::string cut = ( begin > 0 ? "... " : "" ) + shown.substr( begin, end - begin ) + ( end < shown.size() ? " ..." : "" );
         caret = caret - begin + ( begin > 0 ? 4 : 0 );
         shown = std::move( cut );
      }
      out += shown;
      out += '\n';
      out += std::string( caret, ' ' );
      out += "^\n";
   }
   return out;
}

std::string format_json_object( const diagnostic& d )
{
   nlohmann::ordered_json j;
   j[ "file" ] = d.file;
   j[ "line" ] = d.pos.line;
   j[ "column" ] = d.pos.column;
   j[ "severity" ] = severity_name( d.level );
   j[ "code" ] = code_text( d.id );
   j[ "message" ] = d.message;
   return j.dump( -1, ' ', false, nlohmann::json::error_handler_t::replace );
}

}  // namespace benchlog
