// Value syntax per declared type (spec/format.md, "Values"). One source of truth
// used by the validator, the database writer and the converters.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace benchlog {

// What a declared type word means.
enum class value_kind {
   boolean,   // BOOLEAN
   integer,   // INTEGER, INT, BIGINT
   real,      // REAL, DOUBLE
   enum_index,// ENUM
   text,      // STRING, TEXT, VARCHAR(n)
   unknown,   // anything else, including an untyped property
};

value_kind kind_of_type( std::string_view type_word ) noexcept;
// True for the whitelist: BOOLEAN INTEGER REAL ENUM DOUBLE STRING TEXT INT BIGINT VARCHAR(n).
bool is_known_type( std::string_view type_word ) noexcept;

// A cell read as its type.
struct typed_value {
   enum class tag {
      missing,    // empty cell
      nan,        // nan, -nan, NaN, ...
      pos_inf,    // inf, Infinity, ...
      neg_inf,    // -inf
      boolean,
      integer,
      real,
      text,       // a text-typed cell, or any cell of an unknown type
      invalid,    // not of its type
   };
   tag t = tag::missing;
   bool b = false;
   std::int64_t i = 0;
   double r = 0.0;
   std::string_view s;             // the original text
   bool nonstandard = false;       // spelled other than OMPL writes it: true/false, -nan, NaN, -inf, Infinity
   bool comma_decimal = false;     // "0,5" read as 0.5 (OMPL 1.2-1.4.1 under a comma locale)
   bool sentinel = false;          // 1.79769e+308 (DBL_MAX used for "no value")
};

typed_value interpret( std::string_view text, value_kind kind ) noexcept;

// A text value in a numeric column of a stored database as benchlog reads it: the one
// rule of `benchlog merge` (what it stores for a log's cell), `benchlog migrate` (step 4
// repairs a stored text in place) and the readers (report, compare, serve: they keep a
// comma decimal as text until migrate repairs it); spec/database.md, "Deliberate fixes":
//   ""                                           null
//   nan, -nan, NaN, inf, -inf, Infinity, ...     nonfinite (stored as NULL)
//   true / false, in lower case (MoveIt 2)       boolean_word, 1 / 0: `TRUE`, `True` stay text,
//                                                as in a log (the validator's E303)
//   10,3398 (OMPL 1.2-1.4.1 in a comma locale)   comma_decimal, 10.3398
//   a number ("1.5", "-3", "1e-3")               number
//   anything else (" 1", "1 s", "TRUE")          text: no blank is trimmed (SQLite's affinity
//                                                has made numbers of the padded ones already)
// `kind` is the column's declared kind: boolean words in a BOOLEAN column only, comma
// decimals in REAL/DOUBLE only, nothing in a text column; value_kind::unknown (a reader
// that does not look at the type) takes every form.
struct stored_text {
   enum class tag { null, nonfinite, boolean_word, comma_decimal, number, text };
   tag t = tag::text;
   double number = 0;   // boolean_word, comma_decimal, number
};
stored_text read_stored_text( std::string_view text, value_kind kind ) noexcept;

// Exact number syntax checks, without conversion (fast paths for validation).
bool is_integer_text( std::string_view text ) noexcept;   // [+-]?[0-9]+
bool is_real_text( std::string_view text ) noexcept;      // decimal float, nan, inf and their spellings

std::optional< std::int64_t > parse_int64( std::string_view text ) noexcept;
std::optional< std::uint64_t > parse_uint64( std::string_view text ) noexcept;
// Decimal floats plus nan/inf spellings; no comma decimals.
std::optional< double > parse_double( std::string_view text ) noexcept;

// Formats a double with the shortest text that reads back to the same value.
std::string_view format_shortest( double v, char ( &buffer )[ 32 ] ) noexcept;

// How the CSV and JSON Lines writers spell NaN and +-infinity. No spelling loads
// as a number in every reader with default options (tests/readers measures them;
// spec/csv.md and spec/json.md say which reader needs which).
enum class nonfinite_form {
   name,       // CSV NaN, inf, -inf; JSON the strings "nan", "inf", "-inf"
   overflow,   // NaN, 1e999, -1e999 (in JSON not RFC 8259: NaN is Python's spelling)
   null,       // an empty field or null: missing, as in the reference database
};

inline std::optional< nonfinite_form > nonfinite_form_from_string( std::string_view name ) noexcept
{
   if( name == "name" ) {
      return nonfinite_form::name;
   }
   if( name == "overflow" ) {
      return nonfinite_form::overflow;
   }
   if( name == "null" ) {
      return nonfinite_form::null;
   }
   return std::nullopt;
}

}  // namespace benchlog
