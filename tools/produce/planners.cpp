#include "planners.hpp"

#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/planners/syclop/SyclopEST.h>
#include <ompl/control/planners/syclop/SyclopRRT.h>
#include <ompl/geometric/planners/AnytimePathShortening.h>
#include <ompl/geometric/planners/cforest/CForest.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyLBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/rrt/pRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sbl/pSBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <ostream>
#include <set>

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace og = ompl::geometric;

namespace benchlog::produce {

namespace {

template< typename Planner >
planner_info geometric( const char* name )
{
   return { name, planner_kind::geometric, []( const problem& p ) -> ob::PlannerPtr { return std::make_shared< Planner >( p.space_information() ); } };
}

template< typename Planner >
planner_info control( const char* name )
{
   return { name, planner_kind::control, []( const problem& p ) -> ob::PlannerPtr { return std::make_shared< Planner >( p.control->getSpaceInformation() ); } };
}

template< typename Planner >
planner_info syclop( const char* name )
{
   return { name, planner_kind::control, [ name ]( const problem& p ) -> ob::PlannerPtr {
              if( !p.decomposition ) {
                 throw usage_error( std::string( "planner " ) + name + " needs a workspace decomposition, which problem " + p.info->name + " lacks" );
              }
              return std::make_shared< Planner >( p.control->getSpaceInformation(), p.decomposition );
           } };
}

// BIT*'s "current graph vertices" progress property lists the nearest-neighbour structure
// from the progress thread of ompl::tools::Benchmark while the planner changes it: Debian's
// 1.5.2 then crashes now and then (SIGSEGV in NearestNeighborsGNAT::list, about one run
// in twenty on chain). The other progress properties of BIT* read counters only.
template< typename Planner >
class without_vertex_count : public Planner
{
public:
   explicit without_vertex_count( const ob::SpaceInformationPtr& si )
      : Planner( si )
   {
      this->plannerProgressProperties_.erase( "current graph vertices INTEGER" );
   }
};

std::string lowercase( std::string s )
{
   std::transform( s.begin(), s.end(), s.begin(), []( unsigned char c ) { return static_cast< char >( std::tolower( c ) ); } );
   return s;
}

std::string names_of( planner_kind kind )
{
   std::string out;
   for( const auto& info : planner_catalog() ) {
      if( info.kind == kind ) {
         out += ( out.empty() ? "" : " " ) + info.name;
      }
   }
   return out;
}

const planner_info& lookup( const std::string& name, const problem& p )
{
   if( const auto* info = find_planner( name, p.kind() ) ) {
      return *info;
   }
   const auto other = p.kind() == planner_kind::geometric ? planner_kind::control : planner_kind::geometric;
   if( find_planner( name, other ) != nullptr ) {
      throw usage_error( "planner " + name + " is a " + to_string( other ) + " planner, but problem " + p.info->name + " takes " + to_string( p.kind() ) + " planners: " + names_of( p.kind() ) );
   }
   std::string message = "unknown planner '" + name + "'";
   for( const auto& info : planner_catalog() ) {
      if( info.kind == p.kind() && lowercase( info.name ) == lowercase( name ) ) {
         message += " (did you mean " + info.name + "?)";
         break;
      }
   }
   throw usage_error( message + "; " + to_string( p.kind() ) + " planners: " + names_of( p.kind() ) );
}

// Planners that Debian's libompl 1.5.2 (built with assertions) kills on a built-in
// problem, found by running every planner on every problem with 8 seeds.
struct known_abort {
   const char* planner;
   const char* problems;
   const char* cause;
};

constexpr known_abort known_aborts[] = {
   { "LazyLBTRRT", "chain (always) and maze (now and then)", "the assertion v != source_->getId() in LPAstarOnGraph.h" },
};

bool parse_number( const std::string& text, double& value )
{
   char* end = nullptr;
   value = std::strtod( text.c_str(), &end );
   return end != text.c_str() && *end == '\0';
}

struct instance {
   std::string class_name;
   ob::PlannerPtr planner;
};

void set_parameter( const instance& i, const std::string& key, const std::string& value, std::ostream& warnings )
{
   auto& params = i.planner->params();
   if( !params.hasParam( key ) ) {
      std::vector< std::string > names;
      params.getParamNames( names );
      std::string list;
      for( const auto& n : names ) {
         list += ( list.empty() ? "" : " " ) + n;
      }
      throw usage_error( "planner " + i.class_name + " has no parameter '" + key + "' (parameters: " + ( list.empty() ? "none" : list ) + ")" );
   }
   // ParamSet logs its own complaint; ours says which planner and what was given.
   ompl::msg::noOutputHandler();
   bool accepted = false;
   try {
      accepted = params.setParam( key, value );
   }
   catch( const std::exception& ) {  // std::stoi and friends throw out_of_range
   }
   ompl::msg::restorePreviousOutputHandler();
   if( !accepted ) {
      throw usage_error( "planner " + i.planner->getName() + ": invalid value '" + value + "' for parameter " + key );
   }
   // OMPL parses "2.5" for an integer as 2 and clamps some values: say so.
   std::string now;
   double given = 0;
   double stored = 0;
   if( params.getParam( key, now ) && parse_number( value, given ) && parse_number( now, stored ) && std::abs( given - stored ) > 1e-9 * std::max( 1.0, std::abs( given ) ) ) {
      warnings << "benchlog-produce: warning: planner " << i.planner->getName() << ": " << key << "=" << value << " was taken as " << now << '\n';
   }
}

}  // namespace

const std::vector< planner_info >& planner_catalog()
{
   static const std::vector< planner_info > all = [] {
      std::vector< planner_info > out = {
         geometric< without_vertex_count< og::ABITstar > >( "ABITstar" ),
         geometric< og::AITstar >( "AITstar" ),
         geometric< og::AnytimePathShortening >( "AnytimePathShortening" ),
         geometric< og::BFMT >( "BFMT" ),
         geometric< og::BiEST >( "BiEST" ),
         geometric< og::BiRLRT >( "BiRLRT" ),
         geometric< without_vertex_count< og::BITstar > >( "BITstar" ),
         geometric< og::BiTRRT >( "BiTRRT" ),
         geometric< og::BKPIECE1 >( "BKPIECE1" ),
         geometric< og::CForest >( "CForest" ),
         geometric< og::EST >( "EST" ),
         geometric< og::FMT >( "FMT" ),
         geometric< og::InformedRRTstar >( "InformedRRTstar" ),
         geometric< og::KPIECE1 >( "KPIECE1" ),
         geometric< og::LazyLBTRRT >( "LazyLBTRRT" ),
         geometric< og::LazyPRM >( "LazyPRM" ),
         geometric< og::LazyPRMstar >( "LazyPRMstar" ),
         geometric< og::LazyRRT >( "LazyRRT" ),
         geometric< og::LBKPIECE1 >( "LBKPIECE1" ),
         geometric< og::LBTRRT >( "LBTRRT" ),
         geometric< og::PDST >( "PDST" ),
         geometric< og::PRM >( "PRM" ),
         geometric< og::PRMstar >( "PRMstar" ),
         geometric< og::ProjEST >( "ProjEST" ),
         geometric< og::pRRT >( "pRRT" ),
         geometric< og::pSBL >( "pSBL" ),
         geometric< og::RLRT >( "RLRT" ),
         geometric< og::RRT >( "RRT" ),
         geometric< og::RRTConnect >( "RRTConnect" ),
         geometric< og::RRTsharp >( "RRTsharp" ),
         geometric< og::RRTstar >( "RRTstar" ),
         geometric< og::RRTXstatic >( "RRTXstatic" ),
         geometric< og::SBL >( "SBL" ),
         geometric< og::SORRTstar >( "SORRTstar" ),
         geometric< og::SPARS >( "SPARS" ),
         geometric< og::SPARStwo >( "SPARStwo" ),
         geometric< og::SST >( "SST" ),
         geometric< og::STRIDE >( "STRIDE" ),
         geometric< og::TRRT >( "TRRT" ),
         control< oc::EST >( "EST" ),
         control< oc::KPIECE1 >( "KPIECE1" ),
         control< oc::PDST >( "PDST" ),
         control< oc::RRT >( "RRT" ),
         control< oc::SST >( "SST" ),
         syclop< oc::SyclopEST >( "SyclopEST" ),
         syclop< oc::SyclopRRT >( "SyclopRRT" ),
      };
      std::stable_sort( out.begin(), out.end(), []( const planner_info& a, const planner_info& b ) {
         if( a.kind != b.kind ) {
            return a.kind == planner_kind::geometric;
         }
         return lowercase( a.name ) < lowercase( b.name );
      } );
      return out;
   }();
   return all;
}

const planner_info* find_planner( const std::string& name, planner_kind kind )
{
   for( const auto& info : planner_catalog() ) {
      if( info.kind == kind && info.name == name ) {
         return &info;
      }
   }
   return nullptr;
}

std::vector< ob::PlannerPtr > make_planners( const std::vector< std::string >& planner_specs, const std::vector< std::string >& parameters, const problem& p, std::ostream& warnings )
{
   std::vector< instance > instances;
   std::map< std::string, int > uses;  // name -> how many instances carry it
   std::set< std::string > warned;
   for( const auto& text : planner_specs ) {
      const auto expanded = parse_spec( text );
      for( const auto& s : expanded ) {
         const auto& info = lookup( s.name, p );
         for( const auto& known : known_aborts ) {
            if( info.kind == planner_kind::geometric && info.name == known.planner && warned.insert( known.planner ).second ) {
               warnings << "benchlog-produce: warning: " << known.planner << " aborts the program on " << known.problems << ": " << known.cause << '\n';
            }
         }
         instance i{ info.name, info.make( p ) };
         for( const auto& setting : s.settings ) {
            set_parameter( i, setting.key, setting.value, warnings );
         }
         // RRT, RRT[range=0.5], LABEL or LABEL[range=0.5] for a sweep; repeats get #2, #3...
         std::string name = s.label.empty() ? info.name : s.label;
         if( !s.settings.empty() && ( s.label.empty() || expanded.size() > 1 ) ) {
            name += "[" + format_settings( s.settings ) + "]";
         }
         if( const int n = ++uses[ name ]; n > 1 ) {
            name += "#" + std::to_string( n );
         }
         i.planner->setName( name );
         instances.push_back( std::move( i ) );
      }
   }

   // PLANNER may hold '.' and '=' itself (RRT[range=0.5]), so match the known names first.
   for( const auto& text : parameters ) {
      bool matched = false;
      for( const auto& i : instances ) {
         for( const std::string& prefix : { i.planner->getName(), i.class_name } ) {
            if( text.compare( 0, prefix.size() + 1, prefix + "." ) != 0 ) {
               continue;
            }
            const std::string rest = text.substr( prefix.size() + 1 );
            const auto equals = rest.find( '=' );
            if( equals == std::string::npos || equals == 0 ) {
               throw usage_error( "--param '" + text + "': expected PLANNER.KEY=VALUE" );
            }
            set_parameter( i, rest.substr( 0, equals ), rest.substr( equals + 1 ), warnings );
            matched = true;
            break;
         }
      }
      if( !matched ) {
         if( text.find( '.' ) == std::string::npos || text.find( '=' ) == std::string::npos ) {
            throw usage_error( "--param '" + text + "': expected PLANNER.KEY=VALUE" );
         }
         std::string names;
         for( const auto& i : instances ) {
            names += ( names.empty() ? "" : " " ) + i.planner->getName();
         }
         throw usage_error( "--param '" + text + "': no planner of that class or name (planners: " + names + ")" );
      }
   }

   std::vector< ob::PlannerPtr > out;
   for( auto& i : instances ) {
      // BIT* and ABIT* rename themselves to kBITstar and kABITstar in setup() (with a
      // warning) when they keep the default name and use k-nearest neighbours; do it first.
      std::string k_nearest;
      if( ( i.planner->getName() == "BITstar" || i.planner->getName() == "ABITstar" ) && i.planner->params().getParam( "use_k_nearest", k_nearest ) && k_nearest == "1" ) {
         i.planner->setName( "k" + i.planner->getName() );
      }
      out.push_back( std::move( i.planner ) );
   }
   return out;
}

}  // namespace benchlog::produce
