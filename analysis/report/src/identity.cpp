#include "identity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <map>

#include "text.hpp"

namespace benchlog::report::detail {

namespace {

// The fields of an experiment's identity, in the order labels name them.
std::vector< std::string > identity_fields( const database& db )
{
   std::vector< std::string > out{ "timelimit", "memorylimit", "version", "hostname" };
   out.insert( out.end(), db.parameter_columns.begin(), db.parameter_columns.end() );
   return out;
}

std::string cell( const database& db, std::size_t e, const std::string& field )
{
   const auto& x = db.experiments[ e ];
   if( field == "timelimit" ) {
      return std::isnan( x.time_limit ) ? std::string( "?" ) : format_number( x.time_limit );
   }
   if( field == "memorylimit" ) {
      return std::isnan( x.memory_limit ) ? std::string( "?" ) : format_number( x.memory_limit );
   }
   if( field == "version" ) {
      return x.version;
   }
   const auto it = std::find( db.experiment_columns.begin(), db.experiment_columns.end(), field );
   if( it == db.experiment_columns.end() ) {
      return "";
   }
   const auto& v = x.cells[ static_cast< std::size_t >( it - db.experiment_columns.begin() ) ];
   return v ? *v : std::string( "(none)" );
}

std::string shown( const std::string& field, const std::string& value )
{
   if( field == "timelimit" ) {
      return "timelimit " + value + " s";
   }
   if( field == "memorylimit" ) {
      return "memorylimit " + value + " MB";
   }
   if( field == "hostname" ) {
      return "host " + value;
   }
   return field + " " + value;
}

// Seconds since the epoch of "YYYY-MM-DD HH:MM:SS" (OMPL's date, UTC assumed:
// only differences are used); NaN otherwise.
double parse_date( const std::string& text )
{
   std::tm tm{};
   int year = 0;
   int month = 0;
   if( std::sscanf( text.c_str(), "%d-%d-%d%*[ T]%d:%d:%d", &year, &month, &tm.tm_mday, &tm.tm_hour, &tm.tm_min, &tm.tm_sec ) < 3 ) {
      return std::numeric_limits< double >::quiet_NaN();
   }
   tm.tm_year = year - 1900;
   tm.tm_mon = month - 1;
   return static_cast< double >( timegm( &tm ) );
}

}  // namespace

std::vector< std::string > differing_fields( const database& db, const std::vector< std::size_t >& experiments, const std::set< std::string >& excluded )
{
   std::vector< std::string > out;
   for( const auto& field : identity_fields( db ) ) {
      if( excluded.count( field ) > 0 || experiments.empty() ) {
         continue;
      }
      const std::string first = cell( db, experiments.front(), field );
      if( std::any_of( experiments.begin(), experiments.end(), [ & ]( std::size_t e ) { return cell( db, e, field ) != first; } ) ) {
         out.push_back( field );
      }
   }
   return out;
}

std::vector< std::vector< std::string > > experiment_labels( const std::vector< experiment_set >& sets, const std::set< std::string >& excluded, bool pool )
{
   std::vector< std::vector< std::string > > labels( sets.size() );
   // name -> per set, its kept experiments of that name.
   std::map< std::string, std::vector< std::vector< std::size_t > > > by_name;
   for( std::size_t s = 0; s < sets.size(); ++s ) {
      const database& db = *sets[ s ].db;
      labels[ s ].assign( db.experiments.size(), std::string() );
      for( std::size_t e = 0; e < db.experiments.size(); ++e ) {
         if( sets[ s ].keep[ e ] ) {
            auto& per_set = by_name[ db.experiments[ e ].name ];
            per_set.resize( sets.size() );
            per_set[ s ].push_back( e );
         }
      }
   }
   for( const auto& [ name, per_set ] : by_name ) {
      // The fields that differ within any one set.
      std::vector< std::string > fields;
      if( !pool ) {
         for( std::size_t s = 0; s < sets.size(); ++s ) {
            for( const auto& f : differing_fields( *sets[ s ].db, per_set[ s ], excluded ) ) {
               if( std::find( fields.begin(), fields.end(), f ) == fields.end() ) {
                  fields.push_back( f );
               }
            }
         }
      }
      // The shortest subset (in the fields' order) that keeps every set's distinct
      // identities apart; subsets of up to three fields are tried, else all.
      // Each set's distinct identities over those fields (few, however many experiments).
      std::vector< std::set< std::vector< std::string > > > identities( sets.size() );
      for( std::size_t s = 0; s < sets.size(); ++s ) {
         for( std::size_t e : per_set[ s ] ) {
            std::vector< std::string > full;
            for( const auto& f : fields ) {
               full.push_back( cell( *sets[ s ].db, e, f ) );
            }
            identities[ s ].insert( std::move( full ) );
         }
      }
      const auto separates = [ & ]( const std::vector< std::string >& subset ) {
         std::vector< std::size_t > index;
         for( const auto& f : subset ) {
            index.push_back( static_cast< std::size_t >( std::find( fields.begin(), fields.end(), f ) - fields.begin() ) );
         }
         for( const auto& distinct : identities ) {
            std::set< std::vector< std::string > > projected;
            for( const auto& full : distinct ) {
               std::vector< std::string > part;
               for( std::size_t i : index ) {
                  part.push_back( full[ i ] );
               }
               projected.insert( std::move( part ) );
            }
            if( projected.size() != distinct.size() ) {
               return false;
            }
         }
         return true;
      };
      std::vector< std::string > chosen = fields;
      bool found = fields.empty();
      const std::size_t k = fields.size();
      for( std::size_t size = 1; !found && size <= std::min< std::size_t >( 3, k ); ++size ) {
         std::vector< bool > pick( k, false );
         std::fill( pick.begin(), pick.begin() + static_cast< std::ptrdiff_t >( size ), true );
         do {
            std::vector< std::string > subset;
            for( std::size_t i = 0; i < k; ++i ) {
               if( pick[ i ] ) {
                  subset.push_back( fields[ i ] );
               }
            }
            if( separates( subset ) ) {
               chosen = subset;
               found = true;
               break;
            }
         } while( std::prev_permutation( pick.begin(), pick.end() ) );
      }
      if( fields.empty() ) {
         chosen.clear();
      }
      for( std::size_t s = 0; s < sets.size(); ++s ) {
         for( std::size_t e : per_set[ s ] ) {
            std::string suffix;
            for( const auto& f : chosen ) {
               suffix += ( suffix.empty() ? "" : ", " ) + shown( f, cell( *sets[ s ].db, e, f ) );
            }
            labels[ s ][ e ] = suffix.empty() ? name : name + " (" + suffix + ")";
         }
      }
   }
   return labels;
}

std::map< std::string, std::string > planner_settings( const std::string& text )
{
   std::map< std::string, std::string > out;
   std::size_t start = 0;
   while( start < text.size() ) {
      std::size_t end = text.find( '\n', start );
      if( end == std::string::npos ) {
         end = text.size();
      }
      std::string line = text.substr( start, end - start );
      if( !line.empty() && line.front() == ';' ) {
         line.erase( 0, 1 );
      }
      const std::size_t eq = line.find( " = " );
      if( eq != std::string::npos ) {
         out[ line.substr( 0, eq ) ] = line.substr( eq + 3 );
      }
      start = end + 1;
   }
   return out;
}

experiment_origin origin_of( const database& db, const std::vector< std::size_t >& experiments )
{
   experiment_origin o;
   o.first_date = o.last_end = std::numeric_limits< double >::quiet_NaN();
   const auto column = [ & ]( const char* name ) {
      const auto it = std::find( db.experiment_columns.begin(), db.experiment_columns.end(), name );
      return it == db.experiment_columns.end() ? db.experiment_columns.size() : static_cast< std::size_t >( it - db.experiment_columns.begin() );
   };
   const std::size_t host = column( "hostname" );
   const std::size_t date = column( "date" );
   const std::size_t total = column( "totaltime" );
   for( std::size_t e : experiments ) {
      const auto& cells = db.experiments[ e ].cells;
      if( host < cells.size() && cells[ host ] ) {
         o.hosts.insert( *cells[ host ] );
      }
      if( date < cells.size() && cells[ date ] ) {
         const double t = parse_date( *cells[ date ] );
         if( !std::isnan( t ) ) {
            o.first_date = std::isnan( o.first_date ) ? t : std::min( o.first_date, t );
            double length = 0;
            if( total < cells.size() && cells[ total ] ) {
               length = std::strtod( cells[ total ]->c_str(), nullptr );
               length = std::isfinite( length ) && length > 0 ? length : 0;
            }
            o.last_end = std::isnan( o.last_end ) ? t + length : std::max( o.last_end, t + length );
         }
      }
   }
   return o;
}

}  // namespace benchlog::report::detail
