#include "cli_text.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <regex>

namespace benchlog::cli {

namespace {

// Optimal string alignment distance (Damerau-Levenshtein without repeated edits of one substring).
std::size_t distance( std::string_view a, std::string_view b )
{
   std::vector< std::vector< std::size_t > > d( a.size() + 1, std::vector< std::size_t >( b.size() + 1 ) );
   for( std::size_t i = 0; i <= a.size(); ++i ) {
      d[ i ][ 0 ] = i;
   }
   for( std::size_t j = 0; j <= b.size(); ++j ) {
      d[ 0 ][ j ] = j;
   }
   for( std::size_t i = 1; i <= a.size(); ++i ) {
      for( std::size_t j = 1; j <= b.size(); ++j ) {
         const std::size_t cost = a[ i - 1 ] == b[ j - 1 ] ? 0 : 1;
         d[ i ][ j ] = std::min( { d[ i - 1 ][ j ] + 1, d[ i ][ j - 1 ] + 1, d[ i - 1 ][ j - 1 ] + cost } );
         if( i > 1 && j > 1 && a[ i - 1 ] == b[ j - 2 ] && a[ i - 2 ] == b[ j - 1 ] ) {
            d[ i ][ j ] = std::min( d[ i ][ j ], d[ i - 2 ][ j - 2 ] + 1 );
         }
      }
   }
   return d[ a.size() ][ b.size() ];
}

// A bound of CLI11's Range as a person writes it: "1", "0.5"; none for the
// limits of a type (PositiveNumber's DBL_MIN and DBL_MAX, SIZE_MAX).
std::string bound_text( double v )
{
   if( std::abs( v ) >= 1e15 ) {
      return {};
   }
   char buffer[ 32 ];
   std::snprintf( buffer, sizeof( buffer ), "%.15g", v );
   return buffer;
}

std::vector< std::string > option_names( const CLI::App& app )
{
   std::vector< std::string > names;
   for( const CLI::Option* o : app.get_options() ) {
      for( const auto& l : o->get_lnames() ) {
         names.push_back( "--" + l );
      }
      for( const auto& s : o->get_snames() ) {
         names.push_back( "-" + s );
      }
   }
   return names;
}

}  // namespace

std::string closest( std::string_view word, const std::vector< std::string >& candidates )
{
   std::string best;
   std::size_t best_distance = std::max< std::size_t >( 1, word.size() / 3 ) + 1;
   for( const auto& c : candidates ) {
      const std::size_t d = distance( word, c );
      if( d < best_distance && c != word ) {
         best_distance = d;
         best = c;
      }
   }
   return best;
}

std::string parse_error_message( const CLI::App& app, const CLI::ParseError& e )
{
   const std::string what = e.what();
   // Range and PositiveNumber: "NAME: Value V not in range MIN to MAX".
   static const std::regex range( R"(^(.*?): ?Value (\S*) not in range (\S+) to (\S+)$)" );
   std::smatch m;
   if( std::regex_match( what, m, range ) ) {
      const double low = std::strtod( m[ 3 ].str().c_str(), nullptr );
      const std::string high = bound_text( std::strtod( m[ 4 ].str().c_str(), nullptr ) );
      const double given = std::strtod( m[ 2 ].str().c_str(), nullptr );
      std::string rule;
      // PositiveNumber's minimum is DBL_MIN, printed "0.000000": a value refused although
      // it is not below the printed minimum means the bound excludes it.
      if( ( low > 0 && low < 1e-300 ) || ( given == low && high.empty() ) ) {
         rule = high.empty() ? "must be greater than " + bound_text( low ) : "must be greater than " + bound_text( low ) + " and at most " + high;
      }
      else {
         rule = high.empty() ? "must be at least " + bound_text( low ) : "must be from " + bound_text( low ) + " to " + high;
      }
      const std::string value = m[ 2 ].str();
      char* end = nullptr;
      std::strtod( value.c_str(), &end );
      if( value.empty() || *end != '\0' ) {
         return m[ 1 ].str() + ": '" + value + "' is not a number (it " + rule + ")";
      }
      return m[ 1 ].str() + ": " + rule + " (not " + value + ")";
   }
   if( dynamic_cast< const CLI::ExtrasError* >( &e ) != nullptr ) {
      std::string out;
      const auto names = option_names( app );
      for( const auto& extra : app.remaining() ) {
         std::string text = extra;
         if( text.size() < 2 || text[ 0 ] != '-' ) {
            continue;
         }
         const std::string flag = text.substr( 0, text.find( '=' ) );
         out += ( out.empty() ? "" : "; " ) + std::string( "unknown option '" ) + flag + "'";
         if( const std::string guess = closest( flag, names ); !guess.empty() ) {
            out += "; did you mean '" + guess + "'?";
         }
      }
      if( !out.empty() ) {
         return out;
      }
   }
   return what;
}

std::string count( std::size_t n, std::string_view singular, std::string_view plural )
{
   return std::to_string( n ) + " " + std::string( n == 1 ? singular : plural );
}

std::size_t terminal_width()
{
   if( const char* columns = std::getenv( "COLUMNS" ) ) {
      char* end = nullptr;
      const long n = std::strtol( columns, &end, 10 );
      if( end != columns && *end == '\0' && n >= 20 && n <= 1000 ) {
         return std::size_t( n );
      }
   }
   return 100;
}

std::string wrapped( std::string_view head, const std::vector< std::string >& items, std::size_t width, std::size_t indent )
{
   std::string out( head );
   std::size_t line = head.size();
   bool fresh = true;   // nothing after the head yet
   for( std::size_t k = 0; k < items.size(); ++k ) {
      const std::string piece = items[ k ] + ( k + 1 < items.size() ? "," : "" );
      if( !fresh ) {
         if( line + 1 + piece.size() > width ) {
            out += '\n';
            out += std::string( indent, ' ' );
            line = indent;
         }
         else {
            out += ' ';
            ++line;
         }
      }
      fresh = false;
      // An item longer than a line is cut at the line's width.
      std::string_view rest = piece;
      while( line + rest.size() > width && width > line + 10 ) {
         const std::size_t take = width - line;
         out += rest.substr( 0, take );
         out += '\n';
         out += std::string( indent, ' ' );
         rest.remove_prefix( take );
         line = indent;
      }
      out += rest;
      line += rest.size();
   }
   out += '\n';
   return out;
}

std::string wrapped_words( std::string_view head, std::string_view text, std::size_t width, std::size_t indent )
{
   std::string out( head );
   std::size_t line = head.size();
   bool fresh = true;
   while( !text.empty() ) {
      const std::size_t space = text.find( ' ' );
      const std::string_view word = text.substr( 0, space );
      text = space == std::string_view::npos ? std::string_view() : text.substr( space + 1 );
      if( word.empty() ) {
         continue;
      }
      if( !fresh && line + 1 + word.size() > width ) {
         out += '\n';
         out += std::string( indent, ' ' );
         line = indent;
      }
      else if( !fresh ) {
         out += ' ';
         ++line;
      }
      out += word;
      line += word.size();
      fresh = false;
   }
   out += '\n';
   return out;
}

}  // namespace benchlog::cli
