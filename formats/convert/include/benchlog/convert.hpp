// `benchlog convert` as one library call, for every front end (the command, Python):
// a log, or its JSON document (spec/json.md), written as a log in OMPL's layout, as
// the JSON document, as JSON Lines or as a CSV table (spec/csv.md).
#pragma once

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/csv.hpp"
#include "benchlog/diagnostic.hpp"
#include "benchlog/value.hpp"

namespace benchlog {

enum class convert_format { log, json, jsonl, csv };

// "log", "json", "jsonl", "csv"; std::nullopt for anything else.
std::optional< convert_format > convert_format_from_string( std::string_view name ) noexcept;

struct convert_options {
   std::optional< bool > from_json;   // std::nullopt: detected from the first bytes ('{': JSON)
   csv::table table = csv::table::runs;
   std::optional< nonfinite_form > nonfinite;   // csv, jsonl; default: name for csv, null for jsonl
   bool normalize = false;   // log: OMPL's layout exactly (LF, final newline, "; " after every value)
};

struct convert_result {
   // The input's errors (the validator's, the JSON reader's): when there is one, what
   // was written is a part of the conversion and is to be discarded.
   std::vector< diagnostic > diagnostics;
   bool output_failed = false;   // open_output gave no stream: nothing was converted

   bool ok() const noexcept;
};

// Converts `input` ("-": standard input). `open_output` is called once, when writing
// starts: after a whole JSON document (or a log to be written back as a log) has been
// read, so that an invalid one is reported before any output exists; a log to another
// format streams through the validator and the converter in one pass, and is known
// to be valid only at its end. nullptr from it: output_failed.
convert_result convert( const std::string& input, convert_format format, const convert_options& options, const std::function< std::ostream*() >& open_output );

}  // namespace benchlog
