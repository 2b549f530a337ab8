// The OMPL planners benchlog-produce can benchmark, by name, and their configuration.
#pragma once

#include "problems.hpp"
#include "spec.hpp"

#include <ompl/base/Planner.h>

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace benchlog::produce {

struct planner_info {
   std::string name;  // the class name, e.g. "RRTstar"
   planner_kind kind;
   std::function< ompl::base::PlannerPtr( const problem& ) > make;
};

// Geometric planners first, each kind sorted by name.
const std::vector< planner_info >& planner_catalog();
const planner_info* find_planner( const std::string& name, planner_kind kind );

// Allocates the planners for p. Each element of planner_specs is a --planner value,
// NAME[:KEY=VALUE[|VALUE...],...][@LABEL]; each element of parameters a --param value,
// PLANNER.KEY=VALUE, applied afterwards to every instance whose class or name is PLANNER.
// Instances get distinct names (see README.md, "Planner names"). Throws usage_error;
// warns on warnings about values the planner changed (e.g. an integer given as 2.5).
std::vector< ompl::base::PlannerPtr > make_planners( const std::vector< std::string >& planner_specs,
                                                     const std::vector< std::string >& parameters,
                                                     const problem& p,
                                                     std::ostream& warnings );

}  // namespace benchlog::produce
