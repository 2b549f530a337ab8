#include "toy_planners.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <random>

namespace toyplan {

namespace {

using clock = std::chrono::steady_clock;

double seconds_since( clock::time_point start )
{
   return std::chrono::duration< double >( clock::now() - start ).count();
}

double distance( point a, point b )
{
   return std::hypot( a.x - b.x, a.y - b.y );
}

point centre( int x, int y )
{
   return point{ x + 0.5, y + 0.5 };
}

}  // namespace

grid_map grid_map::two_walls( int width, int height )
{
   grid_map m;
   m.m_width = width;
   m.m_height = height;
   m.m_blocked.assign( std::size_t( width * height ), false );
   const int first = width / 3;
   const int second = 2 * width / 3;
   for( int y = 0; y < height; ++y ) {
      // The first wall opens near the top, the second near the bottom: a detour.
      m.m_blocked[ std::size_t( y * width + first ) ] = y < height - 3 || y == height - 1;
      m.m_blocked[ std::size_t( y * width + second ) ] = y > 2 || y == 0;
   }
   return m;
}

bool grid_map::free( int x, int y ) const noexcept
{
   return x >= 0 && y >= 0 && x < m_width && y < m_height && !m_blocked[ std::size_t( y * m_width + x ) ];
}

bool grid_map::segment_free( point a, point b ) const noexcept
{
   const double length = distance( a, b );
   const int steps = std::max( 1, int( std::ceil( length / 0.05 ) ) );
   for( int k = 0; k <= steps; ++k ) {
      const double t = double( k ) / steps;
      if( !free( int( std::floor( a.x + t * ( b.x - a.x ) ) ), int( std::floor( a.y + t * ( b.y - a.y ) ) ) ) ) {
         return false;
      }
   }
   return true;
}

double grid_map::blocked_fraction() const noexcept
{
   return double( std::count( m_blocked.begin(), m_blocked.end(), true ) ) / double( m_blocked.size() );
}

std::string grid_map::picture( point start, point goal ) const
{
   std::string out;
   for( int y = m_height - 1; y >= 0; --y ) {
      for( int x = 0; x < m_width; ++x ) {
         if( x == int( start.x ) && y == int( start.y ) ) {
            out += 'S';
         }
         else if( x == int( goal.x ) && y == int( goal.y ) ) {
            out += 'G';
         }
         else {
            out += free( x, y ) ? '.' : '#';
         }
      }
      out += '\n';
   }
   return out;
}

double result::length() const noexcept
{
   double total = 0.0;
   for( std::size_t k = 1; k < path.size(); ++k ) {
      total += distance( path[ k - 1 ], path[ k ] );
   }
   return total;
}

result a_star( const problem& p, double weight, double time_limit )
{
   const auto start_time = clock::now();
   const grid_map& m = p.map;
   const int w = m.width();
   const auto index = [ w ]( int x, int y ) { return std::size_t( y * w + x ); };
   const int sx = int( p.start.x ), sy = int( p.start.y ), gx = int( p.goal.x ), gy = int( p.goal.y );
   const auto heuristic = [ & ]( int x, int y ) { return weight * distance( centre( x, y ), centre( gx, gy ) ); };

   std::vector< double > cost( std::size_t( w * m.height() ), HUGE_VAL );
   std::vector< std::size_t > parent( cost.size(), std::size_t( -1 ) );
   using entry = std::pair< double, std::size_t >;
   std::priority_queue< entry, std::vector< entry >, std::greater<> > open;
   cost[ index( sx, sy ) ] = 0.0;
   open.emplace( heuristic( sx, sy ), index( sx, sy ) );
   result r;
   while( !open.empty() && seconds_since( start_time ) < time_limit ) {
      const auto [ f, at ] = open.top();
      open.pop();
      const int x = int( at % std::size_t( w ) ), y = int( at / std::size_t( w ) );
      if( f > cost[ at ] + heuristic( x, y ) + 1e-9 ) {
         continue;   // a stale entry
      }
      ++r.iterations;
      if( x == gx && y == gy ) {
         for( std::size_t k = at; k != std::size_t( -1 ); k = parent[ k ] ) {
            r.path.push_back( centre( int( k % std::size_t( w ) ), int( k / std::size_t( w ) ) ) );
         }
         std::reverse( r.path.begin(), r.path.end() );
         r.solved = true;
         break;
      }
      for( int dx = -1; dx <= 1; ++dx ) {
         for( int dy = -1; dy <= 1; ++dy ) {
            const int nx = x + dx, ny = y + dy;
            // Diagonal moves may not cut the corner of a blocked cell.
            if( ( dx == 0 && dy == 0 ) || !m.free( nx, ny ) || !m.free( x + dx, y ) || !m.free( x, y + dy ) ) {
               continue;
            }
            const double c = cost[ at ] + std::hypot( double( dx ), double( dy ) );
            if( c < cost[ index( nx, ny ) ] ) {
               cost[ index( nx, ny ) ] = c;
               parent[ index( nx, ny ) ] = at;
               open.emplace( c + heuristic( nx, ny ), index( nx, ny ) );
            }
         }
      }
   }
   r.time = seconds_since( start_time );
   return r;
}

result random_walk( const problem& p, const random_walk_settings& settings, std::uint64_t seed, double time_limit, const progress_callback& progress )
{
   const auto start_time = clock::now();
   std::mt19937_64 random( seed );
   std::uniform_real_distribution< double > unit( 0.0, 1.0 );
   const grid_map& m = p.map;
   int x = int( p.start.x ), y = int( p.start.y );
   const int gx = int( p.goal.x ), gy = int( p.goal.y );
   std::vector< std::pair< int, int > > walk = { { x, y } };
   std::vector< int > visited( std::size_t( m.width() * m.height() ), -1 );   // position in walk
   visited[ std::size_t( y * m.width() + x ) ] = 0;
   result r;
   static constexpr int moves[ 4 ][ 2 ] = { { 1, 0 }, { -1, 0 }, { 0, 1 }, { 0, -1 } };
   while( !( x == gx && y == gy ) && r.iterations < settings.max_steps && seconds_since( start_time ) < time_limit ) {
      ++r.iterations;
      int nx = x, ny = y;
      if( unit( random ) < settings.goal_bias ) {
         // Greedy: the free neighbour closest to the goal.
         double best = HUGE_VAL;
         for( const auto& d : moves ) {
            const double c = distance( centre( x + d[ 0 ], y + d[ 1 ] ), centre( gx, gy ) );
            if( m.free( x + d[ 0 ], y + d[ 1 ] ) && c < best ) {
               best = c;
               nx = x + d[ 0 ];
               ny = y + d[ 1 ];
            }
         }
      }
      else {
         const auto& d = moves[ random() % 4 ];
         if( m.free( x + d[ 0 ], y + d[ 1 ] ) ) {
            nx = x + d[ 0 ];
            ny = y + d[ 1 ];
         }
      }
      if( nx == x && ny == y ) {
         continue;
      }
      x = nx;
      y = ny;
      // Loop erasure: coming back to a cell cuts the loop away.
      int& seen = visited[ std::size_t( y * m.width() + x ) ];
      if( seen >= 0 ) {
         for( std::size_t k = std::size_t( seen ) + 1; k < walk.size(); ++k ) {
            visited[ std::size_t( walk[ k ].second * m.width() + walk[ k ].first ) ] = -1;
         }
         walk.resize( std::size_t( seen ) + 1 );
      }
      else {
         seen = int( walk.size() );
         walk.emplace_back( x, y );
      }
   }
   if( x == gx && y == gy ) {
      r.solved = true;
      for( const auto& [ cx, cy ] : walk ) {
         r.path.push_back( centre( cx, cy ) );
      }
      progress( seconds_since( start_time ), r.length(), r.iterations );
      // Anytime part: random shortcuts between two waypoints.
      for( std::uint64_t attempt = 0; attempt < settings.shortcut_attempts && r.path.size() > 2 && seconds_since( start_time ) < time_limit; ++attempt ) {
         ++r.iterations;
         std::size_t i = std::size_t( random() % r.path.size() ), j = std::size_t( random() % r.path.size() );
         if( i > j ) {
            std::swap( i, j );
         }
         if( j - i < 2 || !m.segment_free( r.path[ i ], r.path[ j ] ) ) {
            continue;
         }
         r.path.erase( r.path.begin() + std::ptrdiff_t( i ) + 1, r.path.begin() + std::ptrdiff_t( j ) );
         progress( seconds_since( start_time ), r.length(), r.iterations );
      }
   }
   r.time = seconds_since( start_time );
   return r;
}

}  // namespace toyplan
