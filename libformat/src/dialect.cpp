#include <cctype>
#include <cstdlib>

#include "benchlog/parser.hpp"

namespace benchlog {

namespace {

struct dialect_name {
   dialect d;
   const char* name;
};

constexpr dialect_name names[] = {
   { dialect::unknown, "unknown" },
   { dialect::ompl, "ompl" },
   { dialect::moveit_legacy_setup, "moveit-legacy-setup" },
   { dialect::moveit_legacy, "moveit-legacy" },
   { dialect::moveit_legacy_start, "moveit-legacy-start" },
   { dialect::moveit, "moveit" },
   { dialect::moveit2, "moveit2" },
   { dialect::robowflex, "robowflex" },
   { dialect::moveit_benchmark_suite, "moveit-benchmark-suite" },
};

// robowflex prints boost ptimes: "2021-Jul-14 10:11:12.123456".
bool has_month_name( const std::string& date )
{
   return date.size() >= 8 && std::isdigit( static_cast< unsigned char >( date[ 0 ] ) ) && date[ 4 ] == '-' && std::isalpha( static_cast< unsigned char >( date[ 5 ] ) ) && std::isalpha( static_cast< unsigned char >( date[ 6 ] ) ) && std::isalpha( static_cast< unsigned char >( date[ 7 ] ) );
}

}  // namespace

const char* to_string( dialect d ) noexcept
{
   for( const auto& n : names ) {
      if( n.d == d ) {
         return n.name;
      }
   }
   return "unknown";
}

std::optional< dialect > dialect_from_string( const std::string& name )
{
   for( const auto& n : names ) {
      if( name == n.name ) {
         return n.d;
      }
   }
   return std::nullopt;
}

dialect detect_dialect( const preamble& pre ) noexcept
{
   for( const auto& m : pre.metadata ) {
      if( m.text.rfind( "Git ", 0 ) == 0 ) {
         return dialect::moveit_benchmark_suite;
      }
   }
   if( pre.start_name ) {
      return dialect::moveit_legacy_start;
   }
   if( pre.goal_name ) {
      return dialect::moveit_legacy;
   }
   const std::string library = pre.library ? pre.library->value : std::string();
   if( library.rfind( "MoveIt", 0 ) == 0 ) {
      const bool empty_setup = pre.setup && pre.setup->text.empty();
      if( has_month_name( pre.date.value ) || !pre.run_count || empty_setup ) {
         return dialect::robowflex;
      }
      const std::string version = pre.version ? pre.version->value : std::string();
      return std::atoi( version.c_str() ) >= 2 ? dialect::moveit2 : dialect::moveit;
   }
   if( pre.library ) {
      return dialect::ompl;
   }
   // Without a version line only the lines after the setup block tell OMPL
   // before 1.0 from MoveIt legacy L0: a preamble cut short (a syntax error)
   // is no dialect yet.
   if( pre.time_limit.pos.line == 0 ) {
      return dialect::unknown;
   }
   if( !pre.seed && !pre.memory_limit ) {
      return dialect::moveit_legacy_setup;
   }
   return dialect::ompl;
}

}  // namespace benchlog
