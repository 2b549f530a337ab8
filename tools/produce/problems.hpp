// The built-in motion planning problems of benchlog-produce.
#pragma once

#include "spec.hpp"

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/planners/syclop/Decomposition.h>
#include <ompl/geometric/SimpleSetup.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace benchlog::produce {

// Geometric problems take ompl::geometric planners, control problems ompl::control ones.
enum class planner_kind { geometric,
                          control };

const char* to_string( planner_kind kind );

// A knob of a problem; recorded in the log as the experiment property "NAME TYPE = VALUE".
struct problem_parameter {
   std::string name;
   std::string type;  // INTEGER or REAL
   std::string value;
   double min;
   double max;
   std::string description;
};

struct problem_info {
   std::string name;
   planner_kind kind;
   std::string summary;
   std::vector< problem_parameter > parameters;  // with their default values
   std::vector< std::string > default_planners;
};

// Sorted by name.
const std::vector< problem_info >& problem_catalog();
const problem_info* find_problem( const std::string& name );
inline const char* const default_problem = "maze";

// A problem set up for ompl::tools::Benchmark: exactly one of geometric and control is set.
struct problem {
   const problem_info* info = nullptr;
   std::vector< problem_parameter > parameters;  // the values in effect
   ompl::geometric::SimpleSetupPtr geometric;
   ompl::control::SimpleSetupPtr control;
   ompl::control::DecompositionPtr decomposition;  // a workspace grid for Syclop, may be null

   planner_kind kind() const { return info->kind; }
   ompl::base::SpaceInformationPtr space_information() const;
};

// Builds the problem named by s, with s.settings overriding the parameter defaults.
// Throws usage_error for an unknown problem, parameter or bad value.
problem make_problem( const spec& s );

// Projects states onto a workspace point with a fixed grid. Registered as the default
// projection of every built-in state space: Debian's OMPL 1.5.2 aborts in its own
// RealVectorIdentityProjectionEvaluator, which KPIECE1, SBL, PDST and co. would use otherwise.
// The cell sizes count as "set by the user", so StateSpace::setup() keeps this projection.
class workspace_projection : public ompl::base::ProjectionEvaluator
{
public:
   using function = std::function< std::pair< double, double >( const ompl::base::State* ) >;

   workspace_projection( const ompl::base::StateSpace* space, function point, const ompl::base::RealVectorBounds& bounds, double cell_size );

   unsigned int getDimension() const override;
   void project( const ompl::base::State* state, Eigen::Ref< Eigen::VectorXd > projection ) const override;

private:
   function point_;
};

}  // namespace benchlog::produce
