// Which experiments of a database are the same experiment. Experiments that share a
// name but differ in time limit, memory limit, version, host or a benchmark
// parameter are kept apart (`report`, `compare`, `--facet`), each labelled with the
// shortest list of fields that tells it from the others of its name:
// "Benchmark (timelimit 0.01 s)". Pooled only when asked (`--pool`).
#pragma once

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "database.hpp"

namespace benchlog::report::detail {

// The experiments of one database that a side (of compare) or the report reads.
struct experiment_set {
   const database* db = nullptr;
   std::vector< bool > keep;   // per experiment index
};

// One label per experiment of each set (empty for those not kept). The fields that
// differ among a set's experiments of one name, over every set, form the labels;
// `excluded` names fields never used (the columns a selection or a facet is made
// on; "version" when versions are shown apart). With `pool`, the label is the name.
std::vector< std::vector< std::string > > experiment_labels( const std::vector< experiment_set >& sets, const std::set< std::string >& excluded, bool pool );

// The identity fields ("timelimit", "hostname", a parameter column, ...) in which
// the given experiments of one database differ: what a pooled group mixes.
std::vector< std::string > differing_fields( const database& db, const std::vector< std::size_t >& experiments, const std::set< std::string >& excluded );

// The hosts of the given experiments, and the span of time they ran in (seconds since
// the epoch: the earliest start, the latest start + totaltime; NaN when no date parses).
struct experiment_origin {
   std::set< std::string > hosts;
   double first_date = 0;
   double last_end = 0;
};
experiment_origin origin_of( const database& db, const std::vector< std::size_t >& experiments );

// A planner's settings text as the database stores it, "range = 0.1\n;goal_bias = 0.05\n;",
// as key -> value.
std::map< std::string, std::string > planner_settings( const std::string& text );

}  // namespace benchlog::report::detail
