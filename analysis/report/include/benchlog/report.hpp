// `benchlog report`: the plots Planner Arena draws, as one self-contained HTML file
// (inline SVG and CSS, no scripts, nothing fetched from the network).
//
// The report reads only the SQLite database that ompl_benchmark_statistics writes
// (tables experiments, plannerConfigs, runs, and optionally enums and progress),
// opened read-only.
#pragma once

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace benchlog::report {

struct report_options {
   // Experiment names to report (experiments that share a name are one problem,
   // as in Planner Arena); empty = all.
   std::vector< std::string > experiments;
   // Run attributes to plot (`solution_length` or `solution length`); empty = all.
   // The summary table and the solve-time distribution are always shown.
   std::vector< std::string > attributes;
   // Page title; empty = the database's file name.
   std::string title;
   // A comparison section (benchlog compare's tests, spec/compare.md) when either is
   // set: the baseline's and the candidate's experiments (COLUMN=VALUE of the
   // experiments table, all must hold), or a planner pair (baseline, candidate).
   std::vector< std::pair< std::string, std::string > > baseline;
   std::vector< std::pair< std::string, std::string > > candidate;
   std::pair< std::string, std::string > planners;
   // An experiments column (a benchmark parameter such as num_obstacles): the solve
   // time is also drawn in one panel per value, as Planner Arena's "all (separate)".
   std::string facet;
   // Experiments that share a name but differ in time limit, memory limit, host or
   // parameters are separate experiments ("Benchmark (timelimit 0.01 s)") unless
   // pooled; versions of one experiment are shown as before (newest, and the
   // regression view).
   bool pool = false;
   // Under every plot, links that download its SVG and the CSV of its data (data: URIs in
   // the page; analysis/report/README.md gives the sizes).
   bool downloads = true;
};

// Thrown by write_report. Nothing is written to the stream before the database
// has been read completely, so a failure never leaves half a report.
class report_error : public std::runtime_error {
public:
   enum class kind {
      io,        // the file is missing or unreadable, or SQLite failed while reading
      invalid,   // not an SQLite database, not a benchmark database, or an unknown option value
      usage,     // a comparison's selection, planner or attribute that no experiment has
   };

   report_error( kind k, const std::string& message )
      : std::runtime_error( message ),
        m_kind( k )
   {}

   [[nodiscard]] kind error_kind() const noexcept { return m_kind; }

private:
   kind m_kind;
};

// Reads the database at db_path and writes the HTML report to html.
void write_report( const std::string& db_path, std::ostream& html, const report_options& options = {} );

}  // namespace benchlog::report
