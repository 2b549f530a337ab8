// The semantic rules of spec/format.md section 4, checked over parser events.
// Long because it is one handler whose checks share the state of the log being read,
// in the order of section 4; the one-pass row check is cell_check.cpp.
#include "benchlog/validator.hpp"
#include "benchlog/columns.hpp"
#include "benchlog/value.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <istream>
#include <map>
#include <set>
#include <unordered_set>

#include <fmt/format.h>

#include "cell_check.hpp"
#include "sql_words.hpp"
#include "text.hpp"

namespace benchlog {

namespace {

using detail::all_digits;
using detail::cell_check;
using detail::check_cell;
using detail::plain_decimal;

// A message quotes log text: control bytes are escaped so that a terminal shows
// them, and a huge cell (a garbage line of megabytes) is cut in the middle.
std::string readable_message( std::string_view text )
{
   constexpr std::size_t longest = 400;
   constexpr std::size_t head = 240;
   constexpr std::size_t tail = 140;
   std::string out;
   const auto append = [ &out ]( std::string_view part ) {
      for( const char c : part ) {
         const auto u = static_cast< unsigned char >( c );
         if( u < 0x20 || u == 0x7f ) {
            out += fmt::format( "\\x{:02x}", u );
         }
         else {
            out += c;
         }
      }
   };
   if( text.size() > longest ) {
      append( text.substr( 0, head ) );
      out += " ... ";
      append( text.substr( text.size() - tail ) );
   }
   else {
      append( text );
   }
   return out;
}

// A name for a message: NUL and other control bytes as \xHH.
std::string printable( std::string_view name )
{
   std::string out;
   for( const char c : name ) {
      if( static_cast< unsigned char >( c ) < 0x20 || c == 0x7f ) {
         out += fmt::format( "\\x{:02x}", static_cast< unsigned char >( c ) );
      }
      else {
         out += c;
      }
   }
   return out;
}

bool has_control( std::string_view t ) noexcept
{
   return std::any_of( t.begin(), t.end(), []( char c ) { const auto u = static_cast< unsigned char >( c ); return ( u < 0x20 && c != '\t' ) || u == 0x7f; } );
}

// True when the reference's unquoted "ALTER TABLE ... ADD <name> <type>" fails on it.
bool unsafe_for_reference( const std::string& column )
{
   if( column.empty() || std::isdigit( static_cast< unsigned char >( column[ 0 ] ) ) ) {
      return true;
   }
   for( char c : column ) {
      if( !( std::isalnum( static_cast< unsigned char >( c ) ) || c == '_' ) ) {
         return true;
      }
   }
   return detail::is_sql_keyword( column );
}

constexpr std::array< const char*, 12 > fixed_experiment_columns = { "id", "name", "totaltime", "timelimit", "memorylimit", "runcount", "version", "hostname", "cpuinfo", "date", "seed", "setup" };
constexpr std::array< const char*, 3 > fixed_run_columns = { "id", "experimentid", "plannerid" };

bool equals_ignore_case( const std::string& a, const char* b )
{
   const std::string_view v( b );
   return a.size() == v.size() && std::equal( a.begin(), a.end(), v.begin(), []( char x, char y ) { return std::tolower( static_cast< unsigned char >( x ) ) == std::tolower( static_cast< unsigned char >( y ) ); } );
}

std::string lower( std::string s )
{
   for( char& c : s ) {
      c = char( std::tolower( static_cast< unsigned char >( c ) ) );
   }
   return s;
}

}  // namespace

struct validator::impl {
   validate_options options;
   std::string_view input;
   validation_report report;
   dialect detected = dialect::unknown;

   std::map< std::string, std::size_t > enum_sizes;
   std::optional< std::uint64_t > declared_planners;
   position last_dot;

   // The planner being read.
   planner_header planner;
   std::vector< value_kind > kinds;
   std::vector< std::size_t > enum_size_of;   // per column, 0 = no enum
   std::optional< std::uint64_t > declared_runs;
   std::size_t rows = 0;
   position rows_end;   // where the run rows stopped
   bool in_progress = false;
   std::vector< value_kind > progress_kinds;
   std::optional< std::uint64_t > declared_progress_rows;
   std::size_t progress_rows = 0;
   std::optional< std::size_t > time_column;
   std::set< std::string_view > times;

   // The fast path (cell_check.hpp): the columns' rules, and scratch space for
   // the exact path when the parser did not split the row.
   std::vector< detail::column_rule > run_rules;
   std::vector< detail::column_rule > progress_rules;
   static constexpr std::size_t max_plain_samples = 64;
   std::array< std::string_view, max_plain_samples > plain_times;
   std::vector< std::string_view > split_cells;
   std::vector< std::vector< std::string_view > > split_samples;

   // Repeated warnings of one column are reported once, with a count.
   struct repeat {
      std::size_t index;
      std::size_t more = 0;
   };
   std::map< std::pair< std::size_t, code >, repeat > repeats;

   void add( code id, const position& pos, std::string message )
   {
      const code_info& ci = info( id );
      if( ci.level == severity::error ) {
         ++report.errors;
      }
      else if( ci.level == severity::warning ) {
         ++report.warnings;
      }
      if( report.diagnostics.size() >= options.max_diagnostics ) {
         ++report.dropped;
         return;
      }
      diagnostic d;
      d.level = ci.level;
      d.id = id;
      d.message = readable_message( message );
      d.file = report.file;
      d.pos = pos;
      if( pos.line > 0 ) {
         d.source_line = std::string( line_at( input, pos.byte ) );
      }
      report.diagnostics.push_back( std::move( d ) );
   }

   void add_once_per_column( std::size_t column, code id, const position& pos, std::string message )
   {
      const auto key = std::make_pair( column, id );
      const auto it = repeats.find( key );
      if( it != repeats.end() ) {
         ++it->second.more;
         return;
      }
      repeats.emplace( key, repeat{ report.diagnostics.size() } );
      add( id, pos, std::move( message ) );
   }

   void close_repeats()
   {
      for( const auto& [ key, r ] : repeats ) {
         if( r.more > 0 && r.index < report.diagnostics.size() ) {
            report.diagnostics[ r.index ].message += fmt::format( " (and {} more in this column)", r.more );
         }
      }
      repeats.clear();
   }

   // How far the fast path may read from a row: to the end of the input when the
   // row is part of it (it is when the parser made it).
   const char* readable_end( std::string_view line ) const noexcept
   {
      const char* const end = line.data() + line.size();
      const char* const input_end = input.data() + input.size();
      return line.data() >= input.data() && end <= input_end ? input_end : end;
   }

   static position shifted( position p, std::size_t columns )
   {
      p.column += columns;
      p.byte += columns;
      return p;
   }

   std::optional< std::uint64_t > count_of( const count_line& c )
   {
      if( all_digits( c.count ) && c.count.size() <= 18 ) {
         return std::stoull( c.count );
      }
      add( code::bad_count, c.pos, fmt::format( "'{}' is not a count", c.count ) );
      return std::nullopt;
   }

   void check_number( const text_line& t, const char* what, bool integer )
   {
      if( integer ? is_integer_text( t.value ) : is_real_text( t.value ) ) {
         return;
      }
      if( !integer && interpret( t.value, value_kind::real ).comma_decimal ) {
         add( code::comma_decimal, t.pos, fmt::format( "{} '{}' uses a decimal comma", what, t.value ) );
         return;
      }
      add( code::bad_preamble_number, t.pos, fmt::format( "{} '{}' is not {}", what, t.value, integer ? "an integer" : "a number" ) );
   }

   void check_value( const std::string& value, const std::string& type, const position& pos, const std::string& name )
   {
      const value_kind kind = kind_of_type( type );
      switch( check_cell( value, kind, 0 ) ) {
         case cell_check::ok:
            return;
         case cell_check::nonstandard:
            add( kind == value_kind::boolean ? code::boolean_words : code::nonfinite_spelling, pos, fmt::format( "'{}' of '{}' is spelled '{}'", type, name, value ) );
            return;
         case cell_check::comma:
            add( code::comma_decimal, pos, fmt::format( "'{}' of '{}' uses a decimal comma", value, name ) );
            return;
         case cell_check::sentinel:
            add( code::sentinel_value, pos, fmt::format( "'{}' of '{}' is DBL_MAX, a stand-in for no value", value, name ) );
            return;
         case cell_check::bad:
            break;
      }
      const code id = kind == value_kind::boolean ? code::not_boolean : ( kind == value_kind::real ? code::not_real : code::not_integer );
      add( id, pos, fmt::format( "'{}' is not a valid {} value for '{}'", value, type, name ) );
   }

   // Declared properties of a planner or progress section: types, duplicates, columns.
   void check_properties( const std::vector< property_decl >& properties, std::vector< value_kind >& out_kinds, bool progress )
   {
      out_kinds.clear();
      std::map< std::string, const property_decl* > names;
      std::map< std::string, const property_decl* > columns;
      for( const auto& p : properties ) {
         out_kinds.push_back( kind_of_type( p.type ) );
         if( p.type.empty() ) {
            add( code::untyped_run_property, p.pos, fmt::format( "property '{}' has no type", p.name ) );
         }
         else if( !is_known_type( p.type ) ) {
            add( code::unknown_type, shifted( p.pos, p.name.size() + 1 ), fmt::format( "unknown type '{}' of property '{}'", p.type, p.name ) );
         }
         if( const std::size_t nul = p.name.find( '\0' ); nul != std::string::npos ) {
            add( code::nul_in_name, shifted( p.pos, nul ), fmt::format( "property name '{}' contains a NUL byte: no database column can be named so", printable( p.name ) ) );
         }
         else if( has_control( p.name ) ) {
            add( code::control_character, p.pos, "property name contains control characters" );
         }
         if( !names.emplace( p.name, &p ).second ) {
            const property_decl& first = *names[ p.name ];
            // moveit_benchmark_suite (2021-08) writes its fixed 'time REAL' and
            // 'success BOOLEAN' first and again among its metrics: real logs, so
            // not an error; the first declaration wins (spec/format.md 5.9).
            if( !progress && detected == dialect::moveit_benchmark_suite && ( p.name == "time" || p.name == "success" ) && p.type == first.type ) {
               add( code::unreadable_by_reference, p.pos, fmt::format( "property '{}' is listed again (first on line {}), as moveit_benchmark_suite writes it: the reference reader fails with 'duplicate column name'", p.name, first.pos.line ) );
            }
            else {
               add( code::duplicate_property, p.pos, fmt::format( "property '{}' is declared twice (first on line {})", p.name, first.pos.line ) );
            }
            continue;
         }
         const std::string column = run_column_name( p.name );
         const std::string key = lower( column );
         if( const auto it = columns.find( key ); it != columns.end() ) {
            add( code::column_name_collision, p.pos, fmt::format( "property '{}' and '{}' (line {}) both become column '{}'", p.name, it->second->name, it->second->pos.line, column ) );
            continue;
         }
         columns.emplace( key, &p );
         if( !progress ) {
            for( const char* fixed : fixed_run_columns ) {
               if( equals_ignore_case( column, fixed ) ) {
                  add( code::column_name_collision, p.pos, fmt::format( "property '{}' collides with the fixed column '{}' of table runs", p.name, fixed ) );
               }
            }
         }
         else if( equals_ignore_case( column, "runid" ) ) {
            add( code::column_name_collision, p.pos, fmt::format( "property '{}' collides with the fixed column 'runid' of table progress", p.name ) );
         }
         if( unsafe_for_reference( column ) ) {
            add( code::unsafe_property_name, p.pos, fmt::format( "column '{}' of property '{}' breaks the reference reader's unquoted SQL", column, p.name ) );
         }
      }
   }

   void on_preamble( const preamble& pre, dialect d )
   {
      detected = d;
      const position first_line{ 1, 1, 0 };
      if( pre.library && pre.version && pre.version->value.empty() ) {
         add( code::empty_version, pre.library->pos, "the version is empty (stored as 'OMPL version' by the reference)" );
      }
      if( !pre.library && d == dialect::ompl ) {
         add( code::no_version_line, first_line, "no version line: the database records the version 'OMPL 0.0.0'" );
      }
      for( const auto* t : { &pre.experiment, &pre.hostname } ) {
         if( t->value.find( ' ' ) != std::string::npos ) {
            add( code::name_with_spaces, t->pos, fmt::format( "'{}' contains spaces; the reference reader keeps only '{}'", t->value, t->value.substr( t->value.rfind( ' ' ) + 1 ) ) );
         }
         if( has_control( t->value ) ) {
            add( code::control_character, t->pos, "the text contains control characters" );
         }
      }

      // Experiment properties.
      if( pre.experiment_property_count ) {
         if( const auto n = count_of( *pre.experiment_property_count ) ) {
            const std::size_t found = pre.experiment_properties.size();
            if( *n > found ) {
               add( code::experiment_property_count_mismatch, pre.hostname.pos, fmt::format( "expected {} experiment properties, found {}", *n, found ) );
            }
            else if( *n < found ) {
               add( code::experiment_property_count_mismatch, pre.experiment_properties[ *n ].pos, fmt::format( "more experiment properties than the {} declared", *n ) );
            }
         }
      }
      std::map< std::string, const experiment_property* > names;
      std::map< std::string, const experiment_property* > columns;
      for( const auto& p : pre.experiment_properties ) {
         if( p.type.empty() ) {
            add( code::untyped_experiment_property, p.pos, fmt::format( "experiment property '{}' has no type", p.name ) );
         }
         else if( !is_known_type( p.type ) ) {
            add( code::unknown_type, shifted( p.pos, p.name.size() + 1 ), fmt::format( "unknown type '{}' of experiment property '{}'", p.type, p.name ) );
         }
         if( const std::size_t nul = p.name.find( '\0' ); nul != std::string::npos ) {
            add( code::nul_in_name, shifted( p.pos, nul ), fmt::format( "experiment property name '{}' contains a NUL byte: no database column can be named so", printable( p.name ) ) );
         }
         const std::size_t value_column = p.name.size() + ( p.type.empty() ? 0 : p.type.size() + 1 ) + 3;
         check_value( p.value, p.type, shifted( p.pos, value_column ), p.name );
         if( !names.emplace( p.name, &p ).second ) {
            add( code::duplicate_experiment_property, p.pos, fmt::format( "experiment property '{}' is declared twice", p.name ) );
            continue;
         }
         const std::string column = experiment_column_name( p.name );
         const std::string key = lower( column );
         if( const auto it = columns.find( key ); it != columns.end() ) {
            add( code::column_name_collision, p.pos, fmt::format( "experiment properties '{}' and '{}' both become column '{}'", p.name, it->second->name, column ) );
            continue;
         }
         columns.emplace( key, &p );
         for( const char* fixed : fixed_experiment_columns ) {
            if( equals_ignore_case( column, fixed ) ) {
               add( code::column_name_collision, p.pos, fmt::format( "experiment property '{}' collides with the fixed column '{}'", p.name, fixed ) );
            }
         }
         if( unsafe_for_reference( column ) ) {
            add( code::unsafe_property_name, p.pos, fmt::format( "column '{}' of experiment property '{}' breaks the reference reader's unquoted SQL", column, p.name ) );
         }
      }

      // Which dialects the reference reader can read, and how.
      switch( d ) {
         case dialect::moveit_legacy:
            add( code::moveit_legacy_dialect, pre.goal_name->pos, "legacy MoveIt log ('Goal name'): ompl_benchmark_statistics reads it only with --moveit" );
            break;
         case dialect::moveit_legacy_start:
            add( code::unreadable_by_reference, pre.start_name->pos, "the 'Start name' line of this MoveIt legacy fork makes the reference reader fail in both modes" );
            break;
         case dialect::moveit_legacy_setup:
            add( code::unreadable_by_reference, first_line, "MoveIt legacy log without seed and memory limit: the reference reader cannot read it" );
            break;
         case dialect::moveit_benchmark_suite:
            add( code::unreadable_by_reference, pre.metadata.empty() ? first_line : pre.metadata.front().pos, "extra header lines (moveit_benchmark_suite): the reference reader fails at 'Unable to read experiment name'" );
            break;
         default:
            if( !pre.setup ) {
               add( code::unreadable_by_reference, pre.date.pos, "no setup block after the date: the reference reader requires one" );
            }
            else if( !pre.seed ) {
               add( code::unreadable_by_reference, pre.time_limit.pos, "no '<seed> is the random seed' line: the reference reader requires one" );
            }
            else if( !pre.memory_limit ) {
               add( code::unreadable_by_reference, pre.time_limit.pos, "no '<m> MB per run' line: the reference reader requires one" );
            }
            break;
      }
      for( const auto* block : { &pre.setup, &pre.cpuinfo } ) {
         if( *block && !( *block )->text.empty() && ( *block )->text.back() != '\n' ) {
            add( code::setup_without_newline, ( *block )->pos, "the block text does not end with a newline ('...|>>>' ends a line): the reference reader swallows the next block or never stops" );
         }
      }
      if( pre.seed && !is_integer_text( pre.seed->value ) ) {
         add( code::seed_not_integer, pre.seed->pos, fmt::format( "random seed '{}' is not an integer", pre.seed->value ) );
      }
      check_number( pre.time_limit, "time limit", false );
      if( pre.memory_limit ) {
         check_number( *pre.memory_limit, "memory limit", false );
      }
      if( pre.run_count ) {
         check_number( *pre.run_count, "run count", true );
      }
      check_number( pre.total_time, "total time", false );

      // Enums.
      if( pre.enum_count ) {
         if( const auto n = count_of( *pre.enum_count ) ) {
            if( *n != pre.enums.size() ) {
               add( code::enum_count_mismatch, *n > pre.enums.size() ? pre.planner_count.pos : pre.enums[ *n ].pos, fmt::format( "expected {} enums, found {}", *n, pre.enums.size() ) );
            }
         }
      }
      for( const auto& e : pre.enums ) {
         if( !enum_sizes.emplace( e.name, e.values.size() ).second ) {
            add( code::duplicate_enum, e.pos, fmt::format( "enum '{}' is declared twice", e.name ) );
         }
      }
      declared_planners = count_of( pre.planner_count );
   }

   void on_planner_begin( const planner_header& h )
   {
      planner = h;
      ++report.planners;
      if( declared_planners && report.planners == *declared_planners + 1 ) {
         add( code::planner_count_mismatch, h.name.pos, fmt::format( "more planners than the {} declared", *declared_planners ) );
      }
      if( has_control( h.name.value ) ) {
         add( code::control_character, h.name.pos, "the planner name contains control characters" );
      }
      if( const auto n = count_of( h.common_count ) ) {
         if( *n > h.common.size() ) {
            add( code::common_count_mismatch, h.property_count.pos, fmt::format( "expected {} common properties, found {}", *n, h.common.size() ) );
         }
         else if( *n < h.common.size() ) {
            add( code::common_count_mismatch, h.common[ *n ].pos, fmt::format( "more common properties than the {} declared", *n ) );
         }
      }
      std::set< std::string > seen;
      for( const auto& c : h.common ) {
         if( !seen.insert( c.name ).second ) {
            add( code::duplicate_common_property, c.pos, fmt::format( "parameter '{}' is listed twice", c.name ) );
         }
      }
      if( const auto n = count_of( h.property_count ) ) {
         if( *n > h.properties.size() ) {
            add( code::property_count_mismatch, h.run_count.pos, fmt::format( "expected {} properties for each run, found {}", *n, h.properties.size() ) );
         }
         else if( *n < h.properties.size() ) {
            add( code::property_count_mismatch, h.properties[ *n ].pos, fmt::format( "more run properties than the {} declared", *n ) );
         }
      }
      check_properties( h.properties, kinds, false );
      enum_size_of.assign( kinds.size(), 0 );
      for( std::size_t k = 0; k < kinds.size(); ++k ) {
         if( kinds[ k ] == value_kind::enum_index ) {
            const auto it = enum_sizes.find( h.properties[ k ].name );
            if( it == enum_sizes.end() ) {
               add( code::enum_without_declaration, h.properties[ k ].pos, fmt::format( "ENUM property '{}' has no enum line '{}|...'", h.properties[ k ].name, h.properties[ k ].name ) );
            }
            else {
               enum_size_of[ k ] = it->second;
            }
         }
      }
      run_rules.clear();
      for( std::size_t k = 0; k < kinds.size(); ++k ) {
         run_rules.push_back( detail::column_rule{ kinds[ k ], enum_size_of[ k ] } );
      }
      declared_runs = count_of( h.run_count );
      if( declared_runs && *declared_runs == 0 ) {
         add( code::zero_runs, h.run_count.pos, fmt::format( "planner '{}' has no runs", h.name.value ) );
      }
      rows = 0;
      in_progress = false;
      declared_progress_rows.reset();
      progress_rows = 0;
   }

   void cell_problem( std::size_t k, std::string_view cell, const run_view& row, cell_check outcome )
   {
      const position at = shifted( row.pos, std::size_t( cell.data() - row.line.data() ) );
      const auto& p = planner.properties[ k ];
      switch( outcome ) {
         case cell_check::ok:
            return;
         case cell_check::nonstandard:
            if( kinds[ k ] == value_kind::boolean ) {
               add_once_per_column( k, code::boolean_words, at, fmt::format( "BOOLEAN '{}' is written '{}'", p.name, cell ) );
            }
            else {
               add_once_per_column( k, code::nonfinite_spelling, at, fmt::format( "'{}' of '{}' is stored as text by the reference reader", cell, p.name ) );
            }
            return;
         case cell_check::comma:
            add_once_per_column( k, code::comma_decimal, at, fmt::format( "'{}' of '{}' uses a decimal comma", cell, p.name ) );
            return;
         case cell_check::sentinel:
            add_once_per_column( k, code::sentinel_value, at, fmt::format( "'{}' of '{}' is DBL_MAX, a stand-in for no value", cell, p.name ) );
            return;
         case cell_check::bad:
            break;
      }
      switch( kinds[ k ] ) {
         case value_kind::boolean:
            add( code::not_boolean, at, fmt::format( "'{}' is not a BOOLEAN (0 or 1) for '{}'", cell, p.name ) );
            break;
         case value_kind::integer:
            add( code::not_integer, at, fmt::format( "'{}' is not an integer for '{}'", cell, p.name ) );
            break;
         case value_kind::enum_index:
            if( all_digits( cell ) ) {
               add( code::enum_out_of_range, at, fmt::format( "'{}' of '{}' is outside its enum of {} values", cell, p.name, enum_size_of[ k ] ) );
            }
            else {
               add( code::not_integer, at, fmt::format( "'{}' is not an ENUM index for '{}'", cell, p.name ) );
            }
            break;
         default:
            add( code::not_real, at, fmt::format( "'{}' is not a number for '{}'", cell, p.name ) );
            break;
      }
   }

   void on_run( const run_view& row )
   {
      ++rows;
      ++report.runs;
      if( declared_runs && rows > *declared_runs ) {
         // Rows beyond the count are not checked: either the count is wrong or the
         // '.' that ends the planner is missing, and then they are the next planner's
         // lines, each of which would give errors of its own.
         if( rows == *declared_runs + 1 ) {
            // One cell or none, and no ';' at all: the same as no ';' at all.
            const bool not_a_row = row.line.find( ';' ) == std::string_view::npos;
            add( code::run_count_mismatch, row.pos, fmt::format( "more run rows than the {} declared for planner '{}'{}", *declared_runs, planner.name.value, not_a_row ? " (is the '.' that ends the planner missing?)" : "" ) );
         }
         return;
      }
      if( detail::plain_run_row( row.line, readable_end( row.line ), run_rules ) ) {
         return;
      }
      bool trailing = row.trailing_separator;
      if( row.cells == nullptr ) {
         trailing = detail::split_run_row( row.line, split_cells, options.max.max_properties + 1 );
      }
      check_run_cells( row, row.cells != nullptr ? *row.cells : split_cells, trailing );
   }

   // The exact path: every diagnostic of a run row.
   void check_run_cells( const run_view& row, const std::vector< std::string_view >& cells, bool trailing )
   {
      if( !trailing ) {
         add_once_per_column( kinds.size() + 1, code::no_trailing_separator, shifted( row.pos, row.line.size() ), "the row does not end with '; ' (the reference reader loses its last value)" );
      }
      if( cells.size() != kinds.size() ) {
         const position at = cells.size() > kinds.size() ? shifted( row.pos, std::size_t( cells[ kinds.size() ].data() - row.line.data() ) ) : shifted( row.pos, row.line.size() );
         add( code::cell_count_mismatch, at, fmt::format( "the row has {} values, expected {} (one per run property)", cells.size(), kinds.size() ) );
      }
      const std::size_t n = std::min( cells.size(), kinds.size() );
      for( std::size_t k = 0; k < n; ++k ) {
         const std::string_view cell = cells[ k ];
         if( kinds[ k ] == value_kind::real && plain_decimal( cell ) ) {
            continue;
         }
         const cell_check outcome = check_cell( cell, kinds[ k ], enum_size_of[ k ] );
         if( outcome != cell_check::ok ) {
            cell_problem( k, cell, row, outcome );
         }
      }
   }

   void runs_ended( const position& where )
   {
      if( declared_runs && rows < *declared_runs ) {
         add( code::run_count_mismatch, where, fmt::format( "expected {} run rows for planner '{}', found {}", *declared_runs, planner.name.value, rows ) );
      }
   }

   void on_progress_begin( const progress_header& h )
   {
      runs_ended( h.property_count.pos );
      in_progress = true;
      if( const auto n = count_of( h.property_count ) ) {
         if( *n > h.properties.size() ) {
            add( code::progress_property_count_mismatch, h.run_count.pos, fmt::format( "expected {} progress properties, found {}", *n, h.properties.size() ) );
         }
         else if( *n < h.properties.size() ) {
            add( code::progress_property_count_mismatch, h.properties[ *n ].pos, fmt::format( "more progress properties than the {} declared", *n ) );
         }
      }
      check_properties( h.properties, progress_kinds, true );
      time_column.reset();
      for( std::size_t k = 0; k < h.properties.size(); ++k ) {
         if( h.properties[ k ].name == "time" ) {
            time_column = k;
         }
      }
      progress_rules.clear();
      for( const value_kind kind : progress_kinds ) {
         progress_rules.push_back( detail::column_rule{ kind == value_kind::unknown ? value_kind::text : kind, 0 } );
      }
      if( !time_column ) {
         add( code::progress_without_time, h.property_count.pos, "the progress properties have no 'time REAL': the progress table's key needs it" );
      }
      declared_progress_rows = count_of( h.run_count );
      // Against the declared runs when there were more rows (E206 said so already).
      const std::size_t runs_here = declared_runs && rows > *declared_runs ? *declared_runs : rows;
      if( declared_progress_rows && *declared_progress_rows != runs_here ) {
         add( code::progress_run_count_mismatch, h.run_count.pos, fmt::format( "{} progress rows declared for {} runs", *declared_progress_rows, runs_here ) );
      }
      progress_rows = 0;
   }

   void on_progress_run( const progress_run_view& row )
   {
      ++progress_rows;
      if( declared_progress_rows && progress_rows == *declared_progress_rows + 1 ) {
         add( code::progress_run_count_mismatch, row.pos, fmt::format( "more progress rows than the {} declared", *declared_progress_rows ) );
      }
      if( detail::plain_progress_row( row.line, readable_end( row.line ), progress_rules, time_column.value_or( progress_rules.size() ), plain_times.data(), plain_times.size() ) ) {
         return;
      }
      if( row.samples == nullptr ) {
         split_samples.resize( detail::split_progress_row( row.line, split_samples, options.max.max_progress_samples ) );
      }
      check_progress_samples( row, row.samples != nullptr ? *row.samples : split_samples );
   }

   // The exact path: every diagnostic of a progress row.
   void check_progress_samples( const progress_run_view& row, const std::vector< std::vector< std::string_view > >& row_samples )
   {
      times.clear();
      const std::size_t base = kinds.size() + 2;   // repeat keys apart from the run columns
      for( const auto& sample : row_samples ) {
         const std::size_t offset = sample.empty() ? 0 : std::size_t( sample.front().data() - row.line.data() );
         if( sample.size() != progress_kinds.size() ) {
            add( code::progress_value_count_mismatch, shifted( row.pos, offset ), fmt::format( "the progress sample has {} values, expected {}", sample.size(), progress_kinds.size() ) );
            continue;
         }
         for( std::size_t k = 0; k < sample.size(); ++k ) {
            const auto kind = progress_kinds[ k ] == value_kind::unknown ? value_kind::text : progress_kinds[ k ];
            const cell_check outcome = check_cell( sample[ k ], kind, 0 );
            if( outcome == cell_check::bad ) {
               add( code::bad_progress_value, shifted( row.pos, std::size_t( sample[ k ].data() - row.line.data() ) ), fmt::format( "'{}' is not a valid {} value", sample[ k ], kind == value_kind::boolean ? "BOOLEAN" : ( kind == value_kind::real ? "REAL" : "INTEGER" ) ) );
            }
            else if( outcome == cell_check::nonstandard || outcome == cell_check::comma ) {
               add_once_per_column( base + k, outcome == cell_check::comma ? code::comma_decimal : code::nonfinite_spelling, shifted( row.pos, std::size_t( sample[ k ].data() - row.line.data() ) ), fmt::format( "progress value '{}' is stored as text by the reference reader", sample[ k ] ) );
            }
         }
         if( time_column && !times.insert( sample[ *time_column ] ).second ) {
            add_once_per_column( base + progress_kinds.size(), code::duplicate_progress_time, shifted( row.pos, offset ), fmt::format( "a second progress sample at time {} in this run (the database keeps the first)", sample[ *time_column ] ) );
         }
      }
   }

   void on_planner_end( const position& dot )
   {
      if( in_progress ) {
         if( declared_progress_rows && progress_rows < *declared_progress_rows ) {
            add( code::progress_run_count_mismatch, dot, fmt::format( "expected {} progress rows, found {}", *declared_progress_rows, progress_rows ) );
         }
      }
      else {
         runs_ended( dot );
      }
      close_repeats();
      last_dot = dot;
   }

   void on_end( const layout& lines )
   {
      if( declared_planners && report.planners < *declared_planners ) {
         // Where the missing planner should start: the end of the log.
         const std::size_t last_lf = input.rfind( '\n' );
         const std::size_t lines_before = std::size_t( std::count( input.begin(), input.end(), '\n' ) );
         const position at = ( last_lf + 1 == input.size() ) ? position{ lines_before + 1, 1, input.size() } : position{ lines_before + 1, input.size() - ( last_lf == std::string_view::npos ? 0 : last_lf + 1 ) + 1, input.size() };
         add( code::planner_count_mismatch, at, fmt::format( "expected {} planners, found {}", *declared_planners, report.planners ) );
      }
      if( lines.crlf ) {
         add( code::crlf_line_ends, position{ 1, 1, 0 }, "lines end with CR LF" );
      }
      if( lines.cr ) {
         add( code::cr_line_ends, position{ 1, 1, 0 }, "lines end with a lone CR (classic Mac OS); read as LF, as the reference reads them" );
      }
      if( !lines.final_newline ) {
         const std::size_t start = input.rfind( '\n' ) == std::string_view::npos ? 0 : input.rfind( '\n' ) + 1;
         const std::size_t line = std::size_t( std::count( input.begin(), input.end(), '\n' ) ) + 1;
         add( code::no_final_newline, position{ line, input.size() - start + 1, input.size() }, "the last line has no newline" );
      }
   }
};

const diagnostic* validation_report::first_error() const noexcept
{
   for( const auto& d : diagnostics ) {
      if( d.is_error() ) {
         return &d;
      }
   }
   return nullptr;
}

validator::validator( std::string file, validate_options options ) : m( std::make_unique< impl >() )
{
   m->options = std::move( options );
   m->report.file = std::move( file );
}

validator::~validator() = default;

void validator::on_begin( std::string_view /*name*/, std::string_view input )
{
   m->input = input;
}
void validator::on_preamble( const preamble& pre, dialect detected )
{
   m->on_preamble( pre, detected );
}
void validator::on_planner_begin( const planner_header& header )
{
   m->on_planner_begin( header );
}
void validator::on_run( const run_view& row )
{
   m->on_run( row );
}
void validator::on_progress_begin( const progress_header& header )
{
   m->on_progress_begin( header );
}
void validator::on_progress_run( const progress_run_view& row )
{
   m->on_progress_run( row );
}
void validator::on_planner_end( const position& dot )
{
   m->on_planner_end( dot );
}
void validator::on_end( const layout& lines )
{
   m->on_end( lines );
}

validation_report validator::finish( const parse_result& parsed )
{
   auto& r = m->report;
   m->close_repeats();
   for( const auto& d : parsed.diagnostics ) {
      r.diagnostics.push_back( d );
      r.diagnostics.back().file = r.file;
      ++r.errors;
   }
   r.detected = parsed.detected;
   // File order; diagnostics without a position (I/O) first.
   const auto key = []( const diagnostic& d ) { return std::make_pair( d.pos.line != 0, d.pos.byte ); };
   std::stable_sort( r.diagnostics.begin(), r.diagnostics.end(), [ & ]( const diagnostic& a, const diagnostic& b ) { return key( a ) < key( b ); } );
   if( m->options.strict ) {
      for( auto& d : r.diagnostics ) {
         if( d.level == severity::warning ) {
            d.level = severity::error;
         }
      }
      r.errors += r.warnings;
      r.warnings = 0;
   }
   return std::move( r );
}

namespace {

template< typename Parse >
validation_report validate_with( const std::string& name, const validate_options& options, Parse&& parse )
{
   validator check( name, options );
   parse_options po;
   po.force_dialect = options.force_dialect;
   po.max = options.max;
   return check.finish( parse( check, po ) );
}

}  // namespace

validation_report validate_file( const std::string& path, const validate_options& options )
{
   return validate_with( path == "-" ? std::string( "<stdin>" ) : path, options, [ & ]( handler& h, const parse_options& po ) { return parse_file( path, h, po ); } );
}

validation_report validate_stream( std::istream& in, const std::string& name, const validate_options& options )
{
   return validate_with( name, options, [ & ]( handler& h, const parse_options& po ) { return parse_stream( in, name, h, po ); } );
}

validation_report validate_string( std::string_view text, const std::string& name, const validate_options& options )
{
   return validate_with( name, options, [ & ]( handler& h, const parse_options& po ) { return parse_string( text, name, h, po ); } );
}

}  // namespace benchlog
