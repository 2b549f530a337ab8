// The writer API's internals shared by its three files: the recorded data
// (detail::writer_data) and the rules that check and format what is recorded
// (log_writer_rules.cpp). The public API is benchlog/log_writer.hpp.
#pragma once

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <map>
#include <optional>
#include <ostream>
#include <random>
#include <stdexcept>
#include <tuple>
#include <unistd.h>

#include "benchlog/log_writer.hpp"
#include "benchlog/value.hpp"

namespace benchlog {

namespace detail {

// A recorded value: a double formatted when the log is written (the format is a
// setting of the writer), or its final text.
struct cell {
   enum class state : unsigned char { missing, number, text };
   state is = state::missing;
   double real = 0.0;
   std::string text;
};

struct declaration {
   std::string type;         // the type word
   value_kind kind = value_kind::unknown;
   bool from_value = true;   // typed by a value, not by a "name TYPE" key: INTEGER may widen to REAL
   std::size_t column = 0;   // where rows keep its value
};

// The properties of one table section (a planner's runs, its progress, the
// experiment) with the database columns they become, to catch collisions early.
struct property_set {
   enum class table { runs, progress, experiments };
   table of = table::runs;
   std::map< std::string, declaration > types;    // by name
   std::map< std::string, std::string > columns;  // lower-case column -> name
};

// Values by declaration::column; a row is as long as the columns it has seen.
using row = std::vector< cell >;

struct progress_sample {
   double time = 0.0;
   row values;
};

struct run_data {
   row values;
   std::vector< progress_sample > progress;
};

struct planner_data {
   std::string name;
   std::map< std::string, cell > parameters;
   property_set run_properties;
   property_set progress_properties;
   std::vector< run_data > runs;
};

struct writer_data {
   std::string experiment;
   std::string library = "UNKNOWN";
   std::string version = "0.0.0";
   std::string host;
   std::string date;
   property_set experiment_properties;
   row experiment_values;
   std::string setup;
   std::string cpuinfo;
   std::uint64_t seed = 0;
   double time_limit = 0.0;
   double memory_limit = 0.0;
   std::optional< std::uint64_t > run_count;
   std::optional< double > total_time;
   std::vector< std::pair< std::string, std::vector< std::string > > > enums;
   real_format reals = real_format::ompl;
   std::chrono::steady_clock::time_point created = std::chrono::steady_clock::now();
   std::vector< std::unique_ptr< planner_data > > planners;
};

}  // namespace detail

namespace detail::writing {

using detail::cell;
using detail::declaration;
using detail::property_set;

[[noreturn]] void reject( const std::string& message );
bool is_control( char c ) noexcept;
bool has_control( const std::string& s ) noexcept;
bool has_space( const std::string& s ) noexcept;
void check_line( const std::string& s, const char* what );
// A planner name the experiment does not have yet (E218: the runs of two planners of
// one name are pooled by a database, CSV and compare).
void check_new_planner_name( const std::string& name, const std::vector< std::unique_ptr< planner_data > >& planners );
std::string to_lower( std::string s );
std::string column_of( const std::string& name, property_set::table of );
const char* table_name( property_set::table of ) noexcept;
void check_property_name( const std::string& name, property_set::table of );
const char* canonical_word( property_type t ) noexcept;
std::pair< std::string, std::string > split_key( const std::string& key );
void check_cell_text( const std::string& text, const std::string& name );
cell text_cell( std::string text );
cell number_cell( double v );
bool all_digits( const std::string& s ) noexcept;
cell make_cell( const property_value& v, value_kind kind, const std::string& type, const std::string& name );
std::string owner_text( const std::string* planner );
std::pair< const declaration*, cell > admit( property_set& s, const std::string& key, const property_value& v, const std::string* planner );
void store( detail::row& r, const declaration& d, cell c );
const cell* cell_at( const detail::row& r, const declaration& d ) noexcept;
void append_real( std::string& out, double v, real_format f );
std::string format_real( double v, real_format f );
void append_cell( std::string& out, const cell& c, real_format f );
void append_count( std::string& out, std::size_t n, const char* words );
std::vector< std::pair< std::string, const declaration* > > sorted( const property_set& s );
std::string host_name();
std::string local_date( std::chrono::system_clock::time_point t );
void check_block( const std::string& text, const char* what );
std::string block_text( std::string t );
void check_finite( double v, const char* what );

}  // namespace detail::writing

}  // namespace benchlog
