// A planner of a benchlog JSON document (spec/json.md, "Reading"): its header,
// runs with their recorded texts, layout and progress block.
#pragma once

#include <string>

#include "benchlog/model.hpp"
#include "json_tree.hpp"

namespace benchlog::json::detail {

// The planner at `path` (a JSON Pointer, for the shape_error it may throw).
planner planner_of( const node& p, const std::string& path );

}  // namespace benchlog::json::detail
