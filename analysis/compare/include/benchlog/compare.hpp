// `benchlog compare`: did planners get better or worse between a baseline and a
// candidate? Every test, estimate and rule is documented in spec/compare.md.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "benchlog/compare/adjust.hpp"
#include "benchlog/compare/proportions.hpp"
#include "benchlog/compare/survival.hpp"

namespace benchlog::compare {

enum class direction { lower_is_better, higher_is_better, none };

// The direction of an OMPL run attribute (`time`, `solution_length`, ...: spec/compare.md);
// none for attributes it does not know.
direction known_direction( const std::string& column );
const char* direction_name( direction d );

// A practical threshold: a relative change (0.10 = 10 %) or, for rates, points (0.05 = 5 pt).
struct threshold {
   double value = 0.10;
   bool points = false;
};

// Which runs of a database form one side.
struct selection {
   // experiments.<column> = value, all of them (text comparison of the stored value).
   std::vector< std::pair< std::string, std::string > > where;
};

struct input {
   std::string database;   // an SQLite file
   selection select;
   std::string label;      // shown in the output ("baseline" if empty)
};

struct options {
   double alpha = 0.05;
   correction adjust = correction::holm;
   std::map< std::string, threshold > thresholds;     // by attribute; "default" for the rest
   std::map< std::string, direction > directions;     // overrides of the table
   // Attributes to compare; empty = solved, time and the solution's length and cost;
   // "all" = every attribute. A name no side has is a usage error.
   std::vector< std::string > attributes;
   std::vector< std::string > experiments;            // empty = all
   std::size_t min_runs = 10;                         // per side, for a verdict
   double power = 0.8;                                // for the minimum detectable change
   // Match the baseline planner (first) with the candidate planner (second) instead
   // of planners by name (--planners A,B).
   std::pair< std::string, std::string > planner_pair;
   // Pool experiments that share a name but differ in time limit, memory limit,
   // version, host or parameters (kept apart and labelled by default).
   bool pool = false;
};

// The defaults: time 10 %, solved and other rates 5 pt, other attributes 10 %.
threshold threshold_for( const options& o, const std::string& attribute, bool rate );

class compare_error : public std::runtime_error {
public:
   enum class kind { io, invalid, usage };
   compare_error( kind k, const std::string& message ) : std::runtime_error( message ), m_kind( k ) {}
   [[nodiscard]] kind error_kind() const noexcept { return m_kind; }

private:
   kind m_kind;
};

enum class test_kind {
   rate,      // success or another boolean: Wilson, Newcombe, Fisher
   time,      // censored time to solve: Kaplan-Meier, log-rank
   numeric,   // Mann-Whitney, Hodges-Lehmann, Cliff's delta
};

enum class verdict {
   regression,
   improvement,
   within_threshold,       // significant, but smaller than the practical threshold
   no_change,              // not significant
   not_enough_runs,
   not_judged,             // the attribute has no known direction
};
const char* verdict_name( verdict v );

struct runs_needed {
   double change = 0;          // 0.10, 0.25, 0.50
   std::size_t runs = 0;       // per side; 0 = not computable
};

struct attribute_comparison {
   std::string attribute;
   test_kind kind = test_kind::numeric;
   direction better = direction::none;
   std::string test;                         // "Fisher exact", "log-rank", "Mann-Whitney U (exact)", ...
   std::size_t n_baseline = 0, n_candidate = 0;   // runs with a value
   // Rates: the rate and its Wilson interval; time: the Kaplan-Meier median and its
   // interval (NaN: not reached); numeric: the sample median (interval NaN).
   double baseline = 0, candidate = 0;
   interval baseline_ci, candidate_ci;
   // Rates: difference in points (fraction) with Newcombe's interval; time and numeric:
   // the relative change of the median, and for numeric the Hodges-Lehmann shift.
   double change = 0;
   interval change_ci;
   double shift = 0;            // numeric: Hodges-Lehmann; time: hazard ratio (Peto)
   interval shift_ci;
   double cliffs_delta = 0;     // numeric only
   double p = 1;
   double p_adjusted = 1;
   bool in_family = false;      // counted in the correction
   bool constant = false;       // every value of both sides is the same: nothing to test
   double minimum_detectable = 0;   // at `power`: relative (time, numeric) or points (rates); inf = none
   std::vector< runs_needed > needed;
   verdict outcome = verdict::no_change;
   std::vector< std::string > notes;
};

struct group_comparison {
   std::string experiment;
   std::string baseline_planner;
   std::string candidate_planner;
   std::size_t baseline_runs = 0, candidate_runs = 0;
   double time_limit = 0;
   std::vector< std::string > notes;   // settings that differ, same seed for every run, ...
   std::vector< attribute_comparison > attributes;
   // Time to solve per side, for plots (the ECDFs of the report).
   std::vector< observation > baseline_times, candidate_times;
};

struct result {
   std::string baseline_label, candidate_label;
   options used;
   std::vector< group_comparison > groups;
   std::vector< std::string > unmatched;   // "experiment / planner: only in the baseline"
   std::size_t tests = 0;                   // in the family
   std::size_t regressions = 0, improvements = 0;
   std::vector< std::string > warnings;    // wall-clock attributes across hosts or far apart in time
   std::vector< std::string > notes;       // attributes left out by default, ...
   // Why no test was made (empty when some were): a gate must not pass on nothing.
   std::string nothing_compared;
   [[nodiscard]] bool regression() const { return regressions > 0; }
};

// One side's inputs as one SQLite database, for compare and report alike: the file
// itself when `inputs` is one SQLite database; a PostgreSQL database (one target,
// benchlog/backends.hpp) exported into a new database at `scratch`; else the logs
// validated and merged into a new database at `scratch` (the caller removes it).
// Returns its path. Throws compare_error: io (missing file, a directory, database
// or server failure), invalid (a log that fails validation: the message starts
// with its first diagnostic), usage (a database among logs, PostgreSQL in a build
// without it).
std::string load_side( const std::vector< std::string >& inputs, const std::string& scratch );
bool is_database( const std::string& path );   // an SQLite file

// Reads both sides (the same file may serve both, with different selections) and
// compares every matched experiment and planner. Throws compare_error.
result compare( const input& baseline, const input& candidate, const options& o = {} );

// Output. Text: an aligned table, ANSI colours when `colour`.
void write_text( const result& r, std::ostream& out, bool colour, bool show_runs_needed, bool wide = false );
void write_markdown( const result& r, std::ostream& out, bool show_runs_needed );
void write_json( const result& r, std::ostream& out );

// The pieces of the tables, for other renderers (the HTML report).
const std::vector< std::string >& table_header();
std::vector< std::vector< std::string > > table_cells( const group_comparison& g, double power );
std::string group_title( const group_comparison& g );   // "maze / RRTConnect", "maze / RRT -> RRTConnect"
std::string summary_text( const result& r );            // "REGRESSION: 1 regression, ..."

// Parses "time=10%,solved=5pt" into o.thresholds, "length=lower" into o.directions;
// throw compare_error(usage).
void parse_thresholds( const std::string& text, options& o );
void parse_directions( const std::string& text, options& o );
// "column=value" of --baseline/--candidate.
std::pair< std::string, std::string > parse_condition( const std::string& text );

}  // namespace benchlog::compare
