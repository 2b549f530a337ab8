#include "spec.hpp"

#include <algorithm>
#include <cctype>

namespace benchlog::produce {

namespace {

std::string trim( const std::string& s )
{
   const auto first = s.find_first_not_of( " \t" );
   if( first == std::string::npos ) {
      return {};
   }
   return s.substr( first, s.find_last_not_of( " \t" ) - first + 1 );
}

std::vector< std::string > split( const std::string& s, char separator )
{
   std::vector< std::string > parts;
   std::string::size_type begin = 0;
   while( true ) {
      const auto end = s.find( separator, begin );
      parts.push_back( s.substr( begin, end == std::string::npos ? std::string::npos : end - begin ) );
      if( end == std::string::npos ) {
         return parts;
      }
      begin = end + 1;
   }
}

// Names and values end up on lines of the log, and names are read back as one token.
void check_word( const std::string& word, const char* what, const std::string& text )
{
   if( word.empty() ) {
      throw usage_error( std::string( "empty " ) + what + " in '" + text + "'" );
   }
   const auto bad = std::find_if( word.begin(), word.end(), []( unsigned char c ) { return std::isspace( c ) || std::iscntrl( c ); } );
   if( bad != word.end() ) {
      throw usage_error( std::string( what ) + " '" + word + "' contains white space (in '" + text + "')" );
   }
}

}  // namespace

std::vector< spec > parse_spec( const std::string& text )
{
   std::string rest = trim( text );
   spec base;
   if( const auto at = rest.rfind( '@' ); at != std::string::npos ) {
      base.label = trim( rest.substr( at + 1 ) );
      check_word( base.label, "label", text );
      rest = trim( rest.substr( 0, at ) );
   }
   const auto colon = rest.find( ':' );
   base.name = trim( rest.substr( 0, colon ) );
   check_word( base.name, "name", text );

   std::vector< std::vector< std::string > > choices;  // the values of each setting
   if( colon != std::string::npos ) {
      for( const auto& item : split( rest.substr( colon + 1 ), ',' ) ) {
         const auto equals = item.find( '=' );
         if( equals == std::string::npos ) {
            throw usage_error( "expected KEY=VALUE, got '" + trim( item ) + "' (in '" + text + "')" );
         }
         setting s{ trim( item.substr( 0, equals ) ), {} };
         check_word( s.key, "parameter name", text );
         for( const auto& key_seen : base.settings ) {
            if( key_seen.key == s.key ) {
               throw usage_error( "parameter '" + s.key + "' given twice (in '" + text + "'); sweep values are written a|b|c" );
            }
         }
         std::vector< std::string > values;
         for( const auto& v : split( item.substr( equals + 1 ), '|' ) ) {
            values.push_back( trim( v ) );
            check_word( values.back(), "value", text );
         }
         base.settings.push_back( std::move( s ) );
         choices.push_back( std::move( values ) );
      }
   }

   // Cartesian product of the value lists; the last setting varies fastest.
   std::vector< spec > out{ base };
   for( std::size_t i = 0; i < choices.size(); ++i ) {
      std::vector< spec > next;
      for( const auto& partial : out ) {
         for( const auto& value : choices[ i ] ) {
            next.push_back( partial );
            next.back().settings[ i ].value = value;
         }
      }
      out = std::move( next );
   }
   return out;
}

std::string format_settings( const std::vector< setting >& settings )
{
   std::string out;
   for( const auto& s : settings ) {
      if( !out.empty() ) {
         out += ',';
      }
      out += s.key + '=' + s.value;
   }
   return out;
}

}  // namespace benchlog::produce
