#include "problems.hpp"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/planners/syclop/GridDecomposition.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace og = ompl::geometric;

namespace benchlog::produce {

const char* to_string( planner_kind kind )
{
   return kind == planner_kind::geometric ? "geometric" : "control";
}

workspace_projection::workspace_projection( const ob::StateSpace* space, function point, const ob::RealVectorBounds& bounds, double cell_size )
   : ob::ProjectionEvaluator( space ),
     point_( std::move( point ) )
{
   setBounds( bounds );
   setCellSizes( { cell_size, cell_size } );
}

unsigned int workspace_projection::getDimension() const
{
   return 2;
}

void workspace_projection::project( const ob::State* state, Eigen::Ref< Eigen::VectorXd > projection ) const
{
   const auto [ x, y ] = point_( state );
   projection[ 0 ] = x;
   projection[ 1 ] = y;
}

namespace {

// ---- Geometry of the workspaces (the plane, axis-aligned obstacle boxes) ----

constexpr double pi = 3.14159265358979323846;

struct box {
   double x0, y0, x1, y1;
};

bool segment_hits_box( double ax, double ay, double bx, double by, const box& b )
{
   // Liang-Barsky clipping of the segment against the box.
   const double dx = bx - ax;
   const double dy = by - ay;
   const double p[ 4 ] = { -dx, dx, -dy, dy };
   const double q[ 4 ] = { ax - b.x0, b.x1 - ax, ay - b.y0, b.y1 - ay };
   double t0 = 0.0;
   double t1 = 1.0;
   for( int i = 0; i < 4; ++i ) {
      if( p[ i ] == 0.0 ) {
         if( q[ i ] < 0.0 ) {
            return false;
         }
      }
      else {
         const double t = q[ i ] / p[ i ];
         if( p[ i ] < 0.0 ) {
            t0 = std::max( t0, t );
         }
         else {
            t1 = std::min( t1, t );
         }
         if( t0 > t1 ) {
            return false;
         }
      }
   }
   return true;
}

double cross( double ax, double ay, double bx, double by, double cx, double cy )
{
   return ( bx - ax ) * ( cy - ay ) - ( by - ay ) * ( cx - ax );
}

// Closed segments [a,b] and [c,d]; collinear overlaps count.
bool segments_intersect( double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy )
{
   const double d1 = cross( cx, cy, dx, dy, ax, ay );
   const double d2 = cross( cx, cy, dx, dy, bx, by );
   const double d3 = cross( ax, ay, bx, by, cx, cy );
   const double d4 = cross( ax, ay, bx, by, dx, dy );
   if( ( ( d1 > 0 && d2 < 0 ) || ( d1 < 0 && d2 > 0 ) ) && ( ( d3 > 0 && d4 < 0 ) || ( d3 < 0 && d4 > 0 ) ) ) {
      return true;
   }
   const auto on_segment = []( double px, double py, double qx, double qy, double rx, double ry ) {
      return std::min( px, qx ) <= rx && rx <= std::max( px, qx ) && std::min( py, qy ) <= ry && ry <= std::max( py, qy );
   };
   return ( d1 == 0 && on_segment( cx, cy, dx, dy, ax, ay ) ) || ( d2 == 0 && on_segment( cx, cy, dx, dy, bx, by ) ) || ( d3 == 0 && on_segment( ax, ay, bx, by, cx, cy ) ) || ( d4 == 0 && on_segment( ax, ay, bx, by, dx, dy ) );
}

// A rectangle of the given length (along yaw) and width centred at (x, y), against a box:
// separating axis test on the box axes and the rectangle axes.
bool rectangle_hits_box( double x, double y, double yaw, double length, double width, const box& b )
{
   const double ux = std::cos( yaw );
   const double uy = std::sin( yaw );
   const double hl = length / 2;
   const double hw = width / 2;
   // Extent of the rectangle along x and y.
   const double ex = std::abs( ux ) * hl + std::abs( uy ) * hw;
   const double ey = std::abs( uy ) * hl + std::abs( ux ) * hw;
   if( x + ex < b.x0 || x - ex > b.x1 || y + ey < b.y0 || y - ey > b.y1 ) {
      return false;
   }
   // Extent of the box along the rectangle's axes u = (ux, uy) and v = (-uy, ux).
   const double cx = ( b.x0 + b.x1 ) / 2 - x;
   const double cy = ( b.y0 + b.y1 ) / 2 - y;
   const double bw = ( b.x1 - b.x0 ) / 2;
   const double bh = ( b.y1 - b.y0 ) / 2;
   const double along_u = cx * ux + cy * uy;
   const double along_v = -cx * uy + cy * ux;
   if( std::abs( along_u ) > hl + std::abs( ux ) * bw + std::abs( uy ) * bh ) {
      return false;
   }
   return std::abs( along_v ) <= hw + std::abs( uy ) * bw + std::abs( ux ) * bh;
}

bool disk_hits_box( double x, double y, double radius, const box& b )
{
   const double dx = x - std::clamp( x, b.x0, b.x1 );
   const double dy = y - std::clamp( y, b.y0, b.y1 );
   return dx * dx + dy * dy < radius * radius;
}

std::pair< double, double > se2_position( const ob::State* state )
{
   const auto* s = state->as< ob::SE2StateSpace::StateType >();
   return { s->getX(), s->getY() };
}

ob::RealVectorBounds square_bounds( double low, double high )
{
   ob::RealVectorBounds bounds( 2 );
   bounds.setLow( low );
   bounds.setHigh( high );
   return bounds;
}

void register_projection( const ob::StateSpacePtr& space, workspace_projection::function point, const ob::RealVectorBounds& bounds, double cell_size )
{
   space->registerDefaultProjection( std::make_shared< workspace_projection >( space.get(), std::move( point ), bounds, cell_size ) );
}

// ---- Parameter values ----

double number( const problem& p, const std::string& name )
{
   for( const auto& parameter : p.parameters ) {
      if( parameter.name == name ) {
         return std::strtod( parameter.value.c_str(), nullptr );
      }
   }
   throw std::logic_error( "problem parameter " + name + " is not declared" );
}

// The value as it goes into the log: integers plainly, reals in the shortest exact form.
std::string checked_value( const problem_info& info, const problem_parameter& parameter, const std::string& text )
{
   const auto complain = [ & ]( const std::string& why ) {
      return usage_error( "problem " + info.name + ": " + parameter.name + "=" + text + ": " + why );
   };
   char* end = nullptr;
   const double value = std::strtod( text.c_str(), &end );
   if( end == text.c_str() || *end != '\0' || !std::isfinite( value ) ) {
      throw complain( parameter.type == "INTEGER" ? "not an integer" : "not a number" );
   }
   if( parameter.type == "INTEGER" && ( value != std::floor( value ) || text.find_first_of( ".eE" ) != std::string::npos ) ) {
      throw complain( "not an integer" );
   }
   if( value < parameter.min || value > parameter.max ) {
      char range[ 96 ];
      std::snprintf( range, sizeof range, "out of range [%g, %g]", parameter.min, parameter.max );
      throw complain( range );
   }
   if( parameter.type == "INTEGER" ) {
      return std::to_string( static_cast< long long >( value ) );
   }
   char buffer[ 64 ];
   const auto result = std::to_chars( buffer, buffer + sizeof buffer, value );
   return std::string( buffer, result.ptr );
}

// ---- The problems ----

void build_maze( problem& p )
{
   const int walls = static_cast< int >( number( p, "walls" ) );
   const double gap = number( p, "gap" );
   constexpr double half_thickness = 0.01;
   std::vector< box > boxes;
   for( int i = 0; i < walls; ++i ) {
      const double x = ( i + 1 ) / ( walls + 1.0 );
      // Openings alternate between the top and the bottom, 0.05 away from the border.
      const double low = i % 2 == 0 ? 0.95 - gap : 0.05;
      boxes.push_back( { x - half_thickness, 0.0, x + half_thickness, low } );
      boxes.push_back( { x - half_thickness, low + gap, x + half_thickness, 1.0 } );
   }

   auto space = std::make_shared< ob::RealVectorStateSpace >( 2 );
   space->setBounds( 0.0, 1.0 );
   register_projection(
      space, []( const ob::State* s ) {
         const double* v = s->as< ob::RealVectorStateSpace::StateType >()->values;
         return std::make_pair( v[ 0 ], v[ 1 ] );
      },
      square_bounds( 0.0, 1.0 ), 0.05 );

   p.geometric = std::make_shared< og::SimpleSetup >( space );
   p.geometric->setStateValidityChecker( [ boxes ]( const ob::State* s ) {
      const double* v = s->as< ob::RealVectorStateSpace::StateType >()->values;
      if( v[ 0 ] < 0.0 || v[ 0 ] > 1.0 || v[ 1 ] < 0.0 || v[ 1 ] > 1.0 ) {
         return false;
      }
      return std::none_of( boxes.begin(), boxes.end(), [ & ]( const box& b ) { return b.x0 <= v[ 0 ] && v[ 0 ] <= b.x1 && b.y0 <= v[ 1 ] && v[ 1 ] <= b.y1; } );
   } );
   // Motions are checked every 0.5 % of the diagonal (0.007), finer than a wall (0.02).
   p.geometric->getSpaceInformation()->setStateValidityCheckingResolution( 0.005 );
   ob::ScopedState<> start( space );
   ob::ScopedState<> goal( space );
   start[ 0 ] = 0.05;
   start[ 1 ] = 0.05;
   goal[ 0 ] = 0.95;
   goal[ 1 ] = 0.95;
   p.geometric->setStartAndGoalStates( start, goal );
}

void build_se2( problem& p )
{
   const double gap = number( p, "gap" );
   constexpr double length = 1.2;
   constexpr double width = 0.3;
   const std::vector< box > boxes = {
      { 4.8, 0.0, 5.2, 5.0 - gap / 2 },  // a wall across the middle with one opening
      { 4.8, 5.0 + gap / 2, 5.2, 10.0 },
      { 2.0, 6.0, 3.0, 9.0 },
      { 7.0, 1.0, 8.0, 4.0 },
   };

   auto space = std::make_shared< ob::SE2StateSpace >();
   space->setBounds( square_bounds( 0.0, 10.0 ) );
   register_projection( space, se2_position, square_bounds( 0.0, 10.0 ), 0.5 );

   p.geometric = std::make_shared< og::SimpleSetup >( space );
   p.geometric->setStateValidityChecker( [ boxes ]( const ob::State* state ) {
      const auto* s = state->as< ob::SE2StateSpace::StateType >();
      const double x = s->getX();
      const double y = s->getY();
      const double yaw = s->getYaw();
      const double ex = std::abs( std::cos( yaw ) ) * length / 2 + std::abs( std::sin( yaw ) ) * width / 2;
      const double ey = std::abs( std::sin( yaw ) ) * length / 2 + std::abs( std::cos( yaw ) ) * width / 2;
      if( x - ex < 0.0 || x + ex > 10.0 || y - ey < 0.0 || y + ey > 10.0 ) {
         return false;
      }
      return std::none_of( boxes.begin(), boxes.end(), [ & ]( const box& b ) { return rectangle_hits_box( x, y, yaw, length, width, b ); } );
   } );
   p.geometric->getSpaceInformation()->setStateValidityCheckingResolution( 0.005 );
   ob::ScopedState< ob::SE2StateSpace > start( space );
   ob::ScopedState< ob::SE2StateSpace > goal( space );
   start->setXY( 1.5, 1.5 );
   start->setYaw( pi / 2 );
   goal->setXY( 8.5, 8.5 );
   goal->setYaw( pi / 2 );
   p.geometric->setStartAndGoalStates( start, goal );
}

void build_chain( problem& p )
{
   const auto links = static_cast< unsigned int >( number( p, "links" ) );
   const double link_length = 1.0 / links;
   const box obstacle{ 0.3, 0.3, 0.8, 0.8 };

   auto space = std::make_shared< ob::RealVectorStateSpace >( links );
   space->setBounds( -pi, pi );
   const auto tip = [ links, link_length ]( const ob::State* s ) {
      const double* angle = s->as< ob::RealVectorStateSpace::StateType >()->values;
      double x = 0.0;
      double y = 0.0;
      double theta = 0.0;
      for( unsigned int i = 0; i < links; ++i ) {
         theta += angle[ i ];
         x += link_length * std::cos( theta );
         y += link_length * std::sin( theta );
      }
      return std::make_pair( x, y );
   };
   register_projection( space, tip, square_bounds( -1.0, 1.0 ), 0.1 );

   p.geometric = std::make_shared< og::SimpleSetup >( space );
   p.geometric->setStateValidityChecker( [ links, link_length, obstacle ]( const ob::State* s ) {
      const double* angle = s->as< ob::RealVectorStateSpace::StateType >()->values;
      std::vector< double > x( links + 1, 0.0 );
      std::vector< double > y( links + 1, 0.0 );
      double theta = 0.0;
      for( unsigned int i = 0; i < links; ++i ) {
         if( angle[ i ] < -pi || angle[ i ] > pi ) {
            return false;
         }
         theta += angle[ i ];
         x[ i + 1 ] = x[ i ] + link_length * std::cos( theta );
         y[ i + 1 ] = y[ i ] + link_length * std::sin( theta );
         if( segment_hits_box( x[ i ], y[ i ], x[ i + 1 ], y[ i + 1 ], obstacle ) ) {
            return false;
         }
      }
      // Links that do not share a joint must not cross.
      for( unsigned int i = 0; i < links; ++i ) {
         for( unsigned int j = i + 2; j < links; ++j ) {
            if( segments_intersect( x[ i ], y[ i ], x[ i + 1 ], y[ i + 1 ], x[ j ], y[ j ], x[ j + 1 ], y[ j + 1 ] ) ) {
               return false;
            }
         }
      }
      return true;
   } );
   p.geometric->getSpaceInformation()->setStateValidityCheckingResolution( 0.005 );
   // Stretched along +x, then along +y: the box in between makes the chain fold.
   ob::ScopedState<> start( space );
   ob::ScopedState<> goal( space );
   for( unsigned int i = 0; i < links; ++i ) {
      start[ i ] = 0.0;
      goal[ i ] = 0.0;
   }
   goal[ 0 ] = pi / 2;
   p.geometric->setStartAndGoalStates( start, goal );
}

// A grid over the car's workspace, for the Syclop planners.
class workspace_grid : public oc::GridDecomposition
{
public:
   workspace_grid( int cells, const ob::RealVectorBounds& bounds )
      : oc::GridDecomposition( cells, 2, bounds )
   {}

   void project( const ob::State* s, std::vector< double >& coord ) const override
   {
      const auto [ x, y ] = se2_position( s );
      coord = { x, y };
   }

   void sampleFullState( const ob::StateSamplerPtr& sampler, const std::vector< double >& coord, ob::State* s ) const override
   {
      sampler->sampleUniform( s );
      s->as< ob::SE2StateSpace::StateType >()->setXY( coord[ 0 ], coord[ 1 ] );
   }
};

void build_car( problem& p )
{
   constexpr double radius = 0.2;
   constexpr double wheelbase = 0.5;
   const std::vector< box > boxes = { { 3.0, 0.0, 4.0, 6.0 }, { 6.0, 4.0, 7.0, 10.0 } };

   auto space = std::make_shared< ob::SE2StateSpace >();
   space->setBounds( square_bounds( 0.0, 10.0 ) );
   register_projection( space, se2_position, square_bounds( 0.0, 10.0 ), 0.5 );

   auto controls = std::make_shared< oc::RealVectorControlSpace >( space, 2 );
   ob::RealVectorBounds control_bounds( 2 );
   control_bounds.setLow( 0, -1.0 );  // speed
   control_bounds.setHigh( 0, 1.0 );
   control_bounds.setLow( 1, -0.6 );  // steering angle
   control_bounds.setHigh( 1, 0.6 );
   controls->setBounds( control_bounds );

   p.control = std::make_shared< oc::SimpleSetup >( controls );
   p.control->setStateValidityChecker( [ boxes ]( const ob::State* state ) {
      const auto [ x, y ] = se2_position( state );
      if( x < radius || x > 10.0 - radius || y < radius || y > 10.0 - radius ) {
         return false;
      }
      return std::none_of( boxes.begin(), boxes.end(), [ x = x, y = y ]( const box& b ) { return disk_hits_box( x, y, radius, b ); } );
   } );
   p.control->setStatePropagator( []( const ob::State* from, const oc::Control* control, double duration, ob::State* to ) {
      const auto* s = from->as< ob::SE2StateSpace::StateType >();
      const double* u = control->as< oc::RealVectorControlSpace::ControlType >()->values;
      double x = s->getX();
      double y = s->getY();
      double yaw = s->getYaw();
      // Euler steps of at most 0.02 s.
      const int steps = std::max( 1, static_cast< int >( std::ceil( duration / 0.02 ) ) );
      const double dt = duration / steps;
      for( int i = 0; i < steps; ++i ) {
         x += u[ 0 ] * std::cos( yaw ) * dt;
         y += u[ 0 ] * std::sin( yaw ) * dt;
         yaw += u[ 0 ] / wheelbase * std::tan( u[ 1 ] ) * dt;
      }
      auto* r = to->as< ob::SE2StateSpace::StateType >();
      r->setXY( x, y );
      r->setYaw( std::remainder( yaw, 2 * pi ) );
   } );
   const auto& si = p.control->getSpaceInformation();
   si->setPropagationStepSize( 0.1 );
   si->setMinMaxControlDuration( 1, 20 );

   ob::ScopedState< ob::SE2StateSpace > start( space );
   ob::ScopedState< ob::SE2StateSpace > goal( space );
   start->setXY( 1.0, 1.0 );
   start->setYaw( 0.0 );
   goal->setXY( 9.0, 9.0 );
   goal->setYaw( 0.0 );
   p.control->setStartAndGoalStates( start, goal, 0.5 );
   p.decomposition = std::make_shared< workspace_grid >( 10, square_bounds( 0.0, 10.0 ) );
}

using builder = void ( * )( problem& );

struct entry {
   problem_info info;
   builder build;
};

const std::vector< entry >& entries()
{
   static const std::vector< entry > all = {
      { { "car", planner_kind::control, "kinematic car in SE(2) (controls: speed in [-1, 1], steering angle in [-0.6, 0.6]), 10 x 10 workspace with two walls to drive around; goal within 0.5", {}, { "RRT", "KPIECE1", "SST" } }, build_car },
      { { "chain", planner_kind::geometric, "planar kinematic chain (RealVector of joint angles in [-pi, pi], total length 1) that must fold to swing from +x to +y past a box; links must not cross", { { "links", "INTEGER", "6", 2, 30, "number of links" } }, { "RRTConnect", "KPIECE1", "RRTstar" } }, build_chain },
      { { "maze", planner_kind::geometric, "point in the unit square (RealVector 2-D) crossing walls whose openings alternate between top and bottom", { { "gap", "REAL", "0.05", 0.005, 0.5, "width of the opening in each wall" }, { "walls", "INTEGER", "3", 1, 9, "number of walls" } }, { "RRTConnect", "RRT", "KPIECE1", "RRTstar" } }, build_maze },
      { { "se2", planner_kind::geometric, "rigid 1.2 x 0.3 rectangle in SE(2), 10 x 10 workspace with boxes and a wall whose opening is narrower than the robot is long", { { "gap", "REAL", "0.8", 0.35, 5.0, "width of the opening in the wall" } }, { "RRTConnect", "KPIECE1", "BKPIECE1", "RRTstar" } }, build_se2 },
   };
   return all;
}

}  // namespace

const std::vector< problem_info >& problem_catalog()
{
   static const std::vector< problem_info > all = [] {
      std::vector< problem_info > out;
      for( const auto& e : entries() ) {
         out.push_back( e.info );
      }
      return out;
   }();
   return all;
}

const problem_info* find_problem( const std::string& name )
{
   for( const auto& info : problem_catalog() ) {
      if( info.name == name ) {
         return &info;
      }
   }
   return nullptr;
}

ob::SpaceInformationPtr problem::space_information() const
{
   if( geometric ) {
      return geometric->getSpaceInformation();
   }
   return control->getSpaceInformation();
}

problem make_problem( const spec& s )
{
   const auto& all = entries();
   const auto e = std::find_if( all.begin(), all.end(), [ & ]( const entry& candidate ) { return candidate.info.name == s.name; } );
   if( e == all.end() ) {
      std::string names;
      for( const auto& candidate : all ) {
         names += ( names.empty() ? "" : ", " ) + candidate.info.name;
      }
      throw usage_error( "unknown problem '" + s.name + "' (problems: " + names + ")" );
   }
   if( !s.label.empty() ) {
      throw usage_error( "a problem takes no @label (in '" + s.name + "@" + s.label + "')" );
   }
   problem p;
   p.info = find_problem( s.name );
   p.parameters = e->info.parameters;
   for( const auto& setting : s.settings ) {
      const auto parameter = std::find_if( p.parameters.begin(), p.parameters.end(), [ & ]( const problem_parameter& candidate ) { return candidate.name == setting.key; } );
      if( parameter == p.parameters.end() ) {
         std::string names;
         for( const auto& candidate : p.parameters ) {
            names += ( names.empty() ? "" : ", " ) + candidate.name;
         }
         throw usage_error( "problem " + s.name + " has no parameter '" + setting.key + "' (" + ( names.empty() ? std::string( "it has none" ) : "parameters: " + names ) + ")" );
      }
      parameter->value = checked_value( e->info, *parameter, setting.value );
   }
   e->build( p );
   // Path length, as OMPL would pick; set here so that control planners do not warn.
   const auto objective = std::make_shared< ob::PathLengthOptimizationObjective >( p.space_information() );
   if( p.geometric ) {
      p.geometric->setOptimizationObjective( objective );
   }
   else {
      p.control->setOptimizationObjective( objective );
   }
   return p;
}

}  // namespace benchlog::produce
