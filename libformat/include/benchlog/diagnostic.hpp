// Diagnostics with stable codes; the catalogue is spec/errors.md.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/model.hpp"

namespace benchlog {

enum class severity { note, warning, error };

// "note", "warning", "error": the word of the text and JSON forms (spec/errors.md, "Output").
const char* severity_name( severity s ) noexcept;

// What a warning breaks, from worst to mildest (used by `benchlog conform`).
enum class impact {
   invalid,         // errors: the log is not a valid log
   merge,           // the log will not merge (or merges with loss)
   planner_arena,   // Planner Arena will misread the database built from it
   reference,       // ompl_benchmark_statistics fails on it or stores it wrongly
   style,           // harmless deviation from OMPL's own layout
};

// Every diagnostic the project emits. The numeric part of the code never changes
// meaning; new codes are appended.
enum class code {
   // E0xx input
   io_error,                  // E001
   empty_input,               // E002
   // E1xx syntax
   expected_experiment,       // E101
   expected_hostname,         // E102
   expected_date,             // E103
   unterminated_block,        // E104
   bad_block_opening,         // E105
   expected_time_limit,       // E106
   expected_total_time,       // E107
   expected_planner_count,    // E108
   expected_common_count,     // E109
   expected_property_count,   // E110
   expected_run_count,        // E111
   expected_planner_end,      // E112
   expected_progress_count,   // E113
   bad_experiment_property,   // E114
   bad_enum,                  // E115
   trailing_content,          // E116
   limit_exceeded,            // E117
   // E2xx structure and counts
   bad_count,                 // E201
   experiment_property_count_mismatch,  // E202
   planner_count_mismatch,    // E203
   common_count_mismatch,     // E204
   property_count_mismatch,   // E205
   run_count_mismatch,        // E206
   cell_count_mismatch,       // E207
   progress_property_count_mismatch,  // E208
   progress_run_count_mismatch,       // E209
   progress_value_count_mismatch,     // E210
   duplicate_property,        // E211
   duplicate_experiment_property,     // E212
   enum_count_mismatch,       // E213
   duplicate_enum,            // E215
   column_name_collision,     // E216
   nul_in_name,               // E217
   // E3xx values
   not_real,                  // E301
   not_integer,               // E302
   not_boolean,               // E303
   enum_out_of_range,         // E304
   bad_preamble_number,       // E305
   bad_progress_value,        // E306
   // W4xx warnings
   no_trailing_separator,     // W401
   setup_without_newline,     // W402
   untyped_experiment_property,   // W403
   unsafe_property_name,      // W404
   name_with_spaces,          // W405
   boolean_words,             // W406
   nonfinite_spelling,        // W407
   comma_decimal,             // W408
   duplicate_progress_time,   // W409
   empty_version,             // W410
   no_version_line,           // W411
   crlf_line_ends,            // W412
   no_final_newline,          // W413
   unknown_type,              // W414
   moveit_legacy_dialect,     // W415
   unreadable_by_reference,   // W416
   control_character,         // W417
   sentinel_value,            // W418
   progress_without_time,     // W419
   enum_without_declaration,  // W420
   duplicate_common_property, // W421
   untyped_run_property,      // W422
   zero_runs,                 // W423
   seed_not_integer,          // W424
   cr_line_ends,              // W425
   // Appended later (the numeric part of the code says where each belongs).
   binary_input,              // E003
   duplicate_planner,         // E218
};

struct code_info {
   code id;
   const char* text;      // "E101"
   severity level;        // the default severity
   impact breaks;
   const char* summary;   // one line: what is wrong
   const char* fix;       // one line: how to fix it
};

const code_info& info( code c ) noexcept;
const std::vector< code_info >& catalogue();
std::string_view code_text( code c ) noexcept;

struct diagnostic {
   severity level = severity::error;
   code id = code::io_error;
   std::string message;   // lowercase, no trailing period
   std::string file;      // as given on the command line; "<stdin>" for standard input
   position pos;          // line 0 = no position (whole file)
   std::string source_line;   // the line at pos, without its line end

   bool is_error() const noexcept { return level == severity::error; }
};

// "FILE:LINE:COL: error: message [E101]", then the source line (control
// characters escaped) and a caret under the column.
std::string format_text( const diagnostic& d );
// One JSON object (file, line, column, severity, code, message).
std::string format_json_object( const diagnostic& d );

// The line of `text` that contains byte offset `byte`, without its line end.
std::string_view line_at( std::string_view text, std::size_t byte ) noexcept;

}  // namespace benchlog
