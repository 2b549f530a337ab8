// "toyplan": two planners on a 2-D occupancy grid, standing in for any planner
// library that is not OMPL. Nothing here knows about benchlog.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace toyplan {

struct point {
   double x = 0.0;
   double y = 0.0;
};

// A grid of free and blocked cells; cell (x, y) covers [x, x+1) x [y, y+1).
class grid_map {
public:
   // Two walls, each with one narrow gap at the far end from the start.
   static grid_map two_walls( int width, int height );

   int width() const noexcept { return m_width; }
   int height() const noexcept { return m_height; }
   bool free( int x, int y ) const noexcept;
   // True when the straight segment a-b crosses free cells only.
   bool segment_free( point a, point b ) const noexcept;
   double blocked_fraction() const noexcept;
   std::string picture( point start, point goal ) const;

private:
   int m_width = 0;
   int m_height = 0;
   std::vector< bool > m_blocked;
};

struct problem {
   grid_map map;
   point start;   // cell centres
   point goal;
};

// What one run reports; the benchmark turns it into log properties.
struct result {
   bool solved = false;
   double time = 0.0;                  // seconds
   std::vector< point > path;          // waypoints, start to goal, when solved
   std::uint64_t iterations = 0;
   double length() const noexcept;
};

// Called whenever an anytime planner improves its solution.
using progress_callback = std::function< void( double time, double best_cost, std::uint64_t iterations ) >;

// Weighted A* over the 8-connected grid (weight 1 is optimal on the grid).
result a_star( const problem& p, double weight, double time_limit );

// A random walk biased towards the goal, its loops erased, then shortened by
// random shortcuts until the time limit or the attempts run out.
struct random_walk_settings {
   double goal_bias = 0.3;
   std::uint64_t max_steps = 200000;
   std::uint64_t shortcut_attempts = 2000;
};
result random_walk( const problem& p, const random_walk_settings& settings, std::uint64_t seed, double time_limit, const progress_callback& progress );

}  // namespace toyplan
