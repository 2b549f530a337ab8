// The MySQL dump of `ompl_benchmark_statistics -m`: Python's sqlite3 iterdump()
// of the database, rewritten line by line with the reference's substitutions.
#include <sqlite3.h>

#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

#include "benchlog/sqlite.hpp"
#include "detail.hpp"

namespace benchlog::sqlite {

namespace {

constexpr const char* bookkeeping_table = "benchlog_logs";

std::string sql_string( const std::string& s )
{
   std::string out = "'";
   for( char c : s ) {
      out += c;
      if( c == '\'' ) {
         out += '\'';
      }
   }
   return out + "'";
}

std::string double_quote_doubled( const std::string& s )
{
   std::string out;
   for( char c : s ) {
      out += c;
      if( c == '"' ) {
         out += '"';
      }
   }
   return out;
}

// The statements of Python's iterdump() (Lib/sqlite3/dump.py of Python 3.11),
// without the ones the reference drops anyway and without benchlog_logs.
std::vector< std::string > iterdump( sqlite3* db )
{
   std::vector< std::string > lines;
   lines.push_back( "BEGIN TRANSACTION;" );
   std::vector< std::pair< std::string, std::string > > tables;
   {
      statement s( db, "SELECT \"name\", \"sql\" FROM \"sqlite_master\" WHERE \"sql\" NOT NULL AND \"type\" == 'table' ORDER BY \"name\"" );
      while( s.step() ) {
         tables.emplace_back( s.text( 0 ), s.text( 1 ) );
      }
   }
   for( const auto& [ name, sql ] : tables ) {
      if( name == "sqlite_sequence" ) {
         continue;   // its statements contain 'sqlite_sequence', which the reference drops
      }
      if( name == "sqlite_stat1" ) {
         lines.push_back( "ANALYZE \"sqlite_master\";" );
      }
      else if( name.rfind( "sqlite_", 0 ) == 0 || name == bookkeeping_table ) {
         continue;
      }
      else {
         lines.push_back( sql + ";" );
      }
      const std::string ident = double_quote_doubled( name );
      std::vector< std::string > columns;
      {
         statement s( db, "PRAGMA table_info(\"" + ident + "\")" );
         while( s.step() ) {
            columns.push_back( s.text( 1 ) );
         }
      }
      // What iterdump asks SQLite for, with the quotes of the literal escaped.
      std::string select = sql_string( "INSERT INTO \"" + ident + "\" VALUES(" );
      for( std::size_t i = 0; i < columns.size(); ++i ) {
         select += "||quote(\"" + double_quote_doubled( columns[ i ] ) + "\")||" + sql_string( i + 1 < columns.size() ? "," : ")" );
      }
      if( columns.empty() ) {
         select += "||')'";
      }
      statement rows( db, "SELECT " + select + " FROM \"" + ident + "\"" );
      while( rows.step() ) {
         lines.push_back( rows.text( 0 ) + ";" );
      }
   }
   {
      statement s( db, "SELECT \"name\", \"sql\" FROM \"sqlite_master\" WHERE \"sql\" NOT NULL AND \"type\" IN ('index', 'trigger', 'view')" );
      while( s.step() ) {
         lines.push_back( s.text( 1 ) + ";" );
      }
   }
   lines.push_back( "COMMIT;" );
   return lines;
}

bool is_word( char c ) noexcept
{
   return ( c >= 'a' && c <= 'z' ) || ( c >= 'A' && c <= 'Z' ) || ( c >= '0' && c <= '9' ) || c == '_';
}

// re.sub( r"[\n\r\t ]+", " ", line )
std::string collapse_blanks( const std::string& line )
{
   std::string out;
   out.reserve( line.size() );
   bool blank = false;
   for( char c : line ) {
      if( c == '\n' || c == '\r' || c == '\t' || c == ' ' ) {
         blank = true;
         continue;
      }
      if( blank ) {
         out += ' ';
         blank = false;
      }
      out += c;
   }
   if( blank ) {
      out += ' ';
   }
   return out;
}

// re.sub( r"([^'])'X'(.)", r"\1<word>\2", line ): '.' matches anything but '\n'.
std::string replace_quoted_letter( const std::string& line, char letter, const char* word )
{
   std::string out;
   out.reserve( line.size() );
   std::size_t i = 0;
   while( i < line.size() ) {
      if( i + 4 < line.size() && line[ i ] != '\'' && line[ i + 1 ] == '\'' && line[ i + 2 ] == letter && line[ i + 3 ] == '\'' && line[ i + 4 ] != '\n' ) {
         out += line[ i ];
         out += word;
         out += line[ i + 4 ];
         i += 5;
      }
      else {
         out += line[ i++ ];
      }
   }
   return out;
}

std::string replace_all( std::string s, const std::string& from, const std::string& to )
{
   for( std::size_t at = s.find( from ); at != std::string::npos; at = s.find( from, at + to.size() ) ) {
      s.replace( at, from.size(), to );
   }
   return s;
}

std::string rewrite( const std::string& statement )
{
   std::string line = collapse_blanks( statement );
   if( const std::size_t at = line.find( "CREATE TABLE " ); at != std::string::npos ) {
      std::size_t end = at + 13;
      while( end < line.size() && is_word( line[ end ] ) ) {
         ++end;
      }
      const std::string name = line.substr( at + 13, end - at - 13 );
      std::string sub = line.substr( end );
      for( char& c : sub ) {
         if( c == '"' ) {
            c = '`';
         }
      }
      line = "CREATE TABLE IF NOT EXISTS " + name + sub;
      while( !line.empty() && ( line.back() == '\n' || line.back() == '\t' || line.back() == ' ' || line.back() == ';' ) ) {
         line.pop_back();
      }
      line += " ENGINE = InnoDB;\n";
   }
   else if( const std::size_t insert = line.find( "INSERT INTO \"" ); insert != std::string::npos ) {
      std::size_t end = insert + 13;
      while( end < line.size() && is_word( line[ end ] ) ) {
         ++end;
      }
      if( end < line.size() && line[ end ] == '"' ) {
         line = "INSERT INTO " + line.substr( insert + 13, end - insert - 13 ) + line.substr( end + 1 ) + "\n";
         // replace('"', '\"') then replace('"', "'"): every '"' becomes \'.
         line = replace_all( line, "\"", "\\'" );
      }
   }
   line = replace_all( replace_quoted_letter( line, 't', "THIS_IS_TRUE" ), "THIS_IS_TRUE", "1" );
   line = replace_all( replace_quoted_letter( line, 'f', "THIS_IS_FALSE" ), "THIS_IS_FALSE", "0" );
   return replace_all( line, "AUTOINCREMENT", "AUTO_INCREMENT" );
}

}  // namespace

void write_mysql_dump( sqlite3* db, std::ostream& out )
{
   std::vector< std::string > tables;
   {
      statement s( db, "SELECT name FROM sqlite_master WHERE type = 'table'" );
      while( s.step() ) {
         tables.push_back( s.text( 0 ) );
      }
   }
   // The reference drops these last (the second is the pre-2014 name of plannerConfigs).
   const std::vector< std::string > last = { "experiments", "planner_configs" };
   const auto is_last = [ & ]( const std::string& t ) { return t == last[ 0 ] || t == last[ 1 ]; };
   for( const auto& t : tables ) {
      if( t.rfind( "sqlite", 0 ) == 0 || t == bookkeeping_table || is_last( t ) ) {
         continue;
      }
      out << "DROP TABLE IF EXISTS `" << t << "`;\n";
   }
   for( const auto& t : last ) {
      if( std::find( tables.begin(), tables.end(), t ) != tables.end() ) {
         out << "DROP TABLE IF EXISTS `" << t << "`;\n";
      }
   }
   for( const auto& statement : iterdump( db ) ) {
      bool dropped = false;
      for( const char* nope : { "BEGIN TRANSACTION", "COMMIT", "sqlite_sequence", "CREATE UNIQUE INDEX", "CREATE VIEW" } ) {
         if( statement.find( nope ) != std::string::npos ) {
            dropped = true;
            break;
         }
      }
      if( !dropped ) {
         out << rewrite( statement );
      }
   }
}

}  // namespace benchlog::sqlite
