// The report's builder, shared by the files that write its sections: report.cpp
// (the page, the problems, the head and notes), run_sections.cpp (summary, solve
// time, attributes), progress_sections.cpp (progress and versions),
// setup_section.cpp, comparison_sections.cpp (benchlog compare's section and the
// panels per parameter value); labels.cpp holds the naming helpers.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/report.hpp"
#include "database.hpp"
#include "downloads.hpp"
#include "plots.hpp"
#include "statistics.hpp"

namespace benchlog::report::detail {

inline constexpr double nan = std::numeric_limits< double >::quiet_NaN();
inline constexpr std::size_t max_progress_bins = 200;
inline constexpr std::size_t max_block_chars = 20000;  // setup and cpuinfo texts can be huge (MoveIt scenes)

std::string h( std::string_view text );
std::string normalised( std::string name );
bool version_less( const std::string& a, const std::string& b );
std::string version_label( const std::string& version );
std::string unit_suffix( const std::string& column );
std::string category_colour( const std::string& description, std::size_t index );

// Experiments sharing a name and identity (identity.hpp) form one problem; its versions
// are shown apart (the newest, and the regression view).
struct problem {
   std::string name;              // the experiment's label: "Benchmark (timelimit 0.01 s)"
   std::string experiment_name;   // its name in the database
   std::vector< std::size_t > experiments;   // indices into database::experiments
   std::vector< std::size_t > runs;          // all versions
   std::vector< std::string > versions;      // sorted
   std::string shown_version;                // the newest: the performance views show it
   std::vector< std::size_t > shown_runs;
   std::vector< std::size_t > planners;      // with runs in the shown version, global order
   std::map< std::size_t, std::vector< std::size_t > > planner_runs;  // shown runs per planner
};

// Progress aggregated while streaming the table: per problem, planner, column and bin.
struct progress_aggregate {
   double bin_width = 0;     // bin k is centred on k * bin_width
   std::size_t bin_count = 0;
   // [planner][column][bin]
   std::map< std::size_t, std::vector< std::vector< moments > > > bins;
   std::map< std::size_t, std::size_t > runs_with_data;  // per planner
};

class report_builder {
public:
   report_builder( const database& db, const report_options& options )
      : m_db( db ),
        m_options( options )
   {}

   std::string build();

private:
   void make_problems();
   void resolve_attributes();
   void aggregate_progress();

   void write_head();
   void write_problem( std::size_t index, const problem& p );
   void write_summary( const problem& p );
   void write_ecdf( const problem& p );
   void write_attributes( const problem& p );
   void write_progress( std::size_t index, const problem& p );
   void write_regression( const problem& p );
   void write_setup( const problem& p );
   void write_notes();
   void write_comparison();
   void write_facets( const problem& p );

   [[nodiscard]] bool attribute_selected( const std::string& column ) const;
   [[nodiscard]] std::vector< double > usable_values( const run_attribute& a, const std::vector< std::size_t >& runs ) const;
   [[nodiscard]] std::string legend( const problem& p ) const;
   // The figure's SVG and CSV links (downloads.hpp); empty with report_options::downloads off.
   [[nodiscard]] std::string downloads( const std::string& experiment, const std::string& attribute, const std::string& plot, const std::string& title, const chart& c ) const;

   const database& m_db;
   const report_options& m_options;
   std::vector< problem > m_problems;
   std::set< std::string > m_selected_attributes;  // normalised names; empty = all
   std::map< std::size_t, progress_aggregate > m_progress;  // per problem index
   std::string m_out;
};

}  // namespace benchlog::report::detail
