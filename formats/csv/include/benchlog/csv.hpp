// The tables of a log as RFC 4180 CSV (spec/csv.md): runs (default), progress,
// experiments or planners, one header row, columns named as in the database
// that ompl_benchmark_statistics builds. Streams in bounded memory.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/model.hpp"
#include "benchlog/parser.hpp"
#include "benchlog/reference_schema.hpp"
#include "benchlog/value.hpp"

namespace benchlog::csv {

enum class table { runs, progress, experiments, planners };

const char* to_string( table t ) noexcept;
std::optional< table > table_from_string( std::string_view name ) noexcept;

// A handler that writes one table. The header needs every column before the
// first row: the writer finds the planners' columns in the input itself when
// the preamble ends (a quick scan of the header lines), or takes them from
// plan() when its events come from documents (replay), e.g. several logs that
// go into one file. Combine it with a validator through tee_handler.
class writer : public handler {
public:
   // `form`: how NaN and +-infinity are spelled (benchlog/value.hpp).
   writer( std::ostream& out, table which, nonfinite_form form = nonfinite_form::name );
   ~writer() override;
   writer( const writer& ) = delete;
   writer& operator=( const writer& ) = delete;

   // The columns of these documents; call before their events.
   void plan( const std::vector< const document* >& docs );
   // The header row alone (a table without rows); done by the first preamble otherwise.
   void write_header();
   // The `experimentid` (experiments: `id`) of the next experiment, e.g. a database's
   // experiments.id; by default the experiments are numbered 1, 2, ... in order.
   void set_experiment_id( std::int64_t id );

   // The writer splits the rows itself (libformat's row scanner, row_scan.hpp).
   bool wants_cells() const override { return false; }
   void on_begin( std::string_view name, std::string_view input ) override;
   void on_preamble( const preamble& pre, dialect detected ) override;
   void on_planner_begin( const planner_header& header ) override;
   void on_run( const run_view& row ) override;
   void on_progress_begin( const progress_header& header ) override;
   void on_progress_run( const progress_run_view& row ) override;
   void on_end( const layout& lines ) override;

   // The columns of the header row.
   const std::vector< std::string >& columns() const noexcept;

private:
   struct impl;
   std::unique_ptr< impl > m;
};

// The header lines of a log's planners, found without parsing the rows:
// (run properties, progress properties, common property names) per planner.
struct planner_columns {
   std::vector< std::string > run_properties;        // names as in the log ("solution length")
   std::vector< std::string > progress_properties;
   std::vector< std::string > common_properties;
};

// Scans the planner blocks that start at byte `start` (the line after "<n> planners").
// Returns std::nullopt when the blocks do not follow their counts (the parser then decides).
std::optional< std::vector< planner_columns > > scan_planners( std::string_view input, std::size_t start );

// The reference's experiments.version: "<library> <version>", "OMPL 0.0.0" without a version line.
std::string reference_version( const preamble& pre );

// The fixed columns of a log's experiments row, in the table's order, with the reference's
// conventions (runcount -1 when absent, `version` as reference_version gives it, which the
// caller keeps alive); used by the CSV writer and the Python module's experiment table.
template< typename Cell >
void for_each_experiment_cell( const preamble& pre, std::string_view version, Cell&& cell )
{
   static const std::string minus_one = "-1";
   const auto or_empty = []( const auto& line ) { return line ? std::string_view( line->value ) : std::string_view(); };
   const auto text_or_empty = []( const auto& block ) { return block ? std::string_view( block->text ) : std::string_view(); };
   // In the order of reference_schema::experiments after its id.
   const std::string_view cells[] = { pre.experiment.value,
                                      pre.total_time.value,
                                      pre.time_limit.value,
                                      or_empty( pre.memory_limit ),
                                      pre.run_count ? std::string_view( pre.run_count->value ) : std::string_view( minus_one ),
                                      version,
                                      pre.hostname.value,
                                      text_or_empty( pre.cpuinfo ),
                                      pre.date.value,
                                      or_empty( pre.seed ),
                                      text_or_empty( pre.setup ) };
   static_assert( std::size( cells ) + 1 == std::size( reference_schema::experiment_columns ) );
   for( std::size_t k = 0; k < std::size( cells ); ++k ) {
      const reference_schema::column& c = reference_schema::experiments[ k + 1 ];
      cell( c.name, cells[ k ], c.kind );
   }
}

}  // namespace benchlog::csv
