// The validator's checks of the preamble and of each planner's header: declared
// counts, numbers, types, property names and the database columns they become.
#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "benchlog/ascii.hpp"
#include "benchlog/reference_schema.hpp"
#include "benchlog/value.hpp"
#include "sql_words.hpp"
#include "validator_impl.hpp"

namespace benchlog {

namespace {

using detail::all_digits;
using detail::cell_check;
using detail::check_cell;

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

std::string lower( std::string s )
{
   for( char& c : s ) {
      c = char( std::tolower( static_cast< unsigned char >( c ) ) );
   }
   return s;
}

}  // namespace

std::optional< std::uint64_t > validator::impl::count_of( const count_line& c )
{
   if( all_digits( c.count ) && c.count.size() <= 18 ) {
      return std::stoull( c.count );
   }
   add( code::bad_count, c.pos, fmt::format( "'{}' is not a count", c.count ) );
   return std::nullopt;
}

void validator::impl::check_number( const text_line& t, const char* what, bool integer )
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

void validator::impl::check_value( const std::string& value, const std::string& type, const position& pos, const std::string& name )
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
void validator::impl::check_properties( const std::vector< property_decl >& properties, std::vector< value_kind >& out_kinds, bool progress )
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
         for( const auto& fixed : reference_schema::runs ) {
            if( iequals( column, fixed.name ) ) {
               add( code::column_name_collision, p.pos, fmt::format( "property '{}' collides with the fixed column '{}' of table runs", p.name, fixed.name ) );
            }
         }
      }
      else if( iequals( column, "runid" ) ) {
         add( code::column_name_collision, p.pos, fmt::format( "property '{}' collides with the fixed column 'runid' of table progress", p.name ) );
      }
      if( unsafe_for_reference( column ) ) {
         add( code::unsafe_property_name, p.pos, fmt::format( "column '{}' of property '{}' breaks the reference reader's unquoted SQL", column, p.name ) );
      }
   }
}

void validator::impl::on_preamble( const preamble& pre, dialect d )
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
      for( const auto& fixed : reference_schema::experiments ) {
         if( iequals( column, fixed.name ) ) {
            add( code::column_name_collision, p.pos, fmt::format( "experiment property '{}' collides with the fixed column '{}'", p.name, fixed.name ) );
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

void validator::impl::on_planner_begin( const planner_header& h )
{
   planner = h;
   ++report.planners;
   if( declared_planners && report.planners == *declared_planners + 1 ) {
      add( code::planner_count_mismatch, h.name.pos, fmt::format( "more planners than the {} declared", *declared_planners ) );
   }
   if( has_control( h.name.value ) ) {
      add( code::control_character, h.name.pos, "the planner name contains control characters" );
   }
   // Two blocks of one name and the same parameters are one planner whose runs were
   // written in two blocks (an export of a database whose runs interleave); with other
   // parameters they are two planners that every reader would pool.
   seen_planner here{ h.name.pos.line, {} };
   for( const auto& c : h.common ) {
      here.parameters.emplace_back( c.name, c.value );
   }
   std::sort( here.parameters.begin(), here.parameters.end() );
   if( const auto [ first, fresh ] = planners_seen.emplace( h.name.value, here ); !fresh && first->second.parameters != here.parameters ) {
      add( code::duplicate_planner, h.name.pos, fmt::format( "planner '{}' appears twice in the experiment with other parameters (first at line {}): the runs of both would be pooled as one planner", h.name.value, first->second.line ) );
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
   std::vector< detail::column_rule > columns;
   columns.reserve( kinds.size() );
   for( std::size_t k = 0; k < kinds.size(); ++k ) {
      columns.push_back( detail::column_rule{ kinds[ k ], enum_size_of[ k ] } );
   }
   run_rules = detail::make_run_row_rules( std::move( columns ) );
   declared_runs = count_of( h.run_count );
   if( declared_runs && *declared_runs == 0 ) {
      add( code::zero_runs, h.run_count.pos, fmt::format( "planner '{}' has no runs", h.name.value ) );
   }
   rows = 0;
   in_progress = false;
   declared_progress_rows.reset();
   progress_rows = 0;
}

void validator::on_preamble( const preamble& pre, dialect detected )
{
   m->on_preamble( pre, detected );
}
void validator::on_planner_begin( const planner_header& header )
{
   m->on_planner_begin( header );
}

}  // namespace benchlog
