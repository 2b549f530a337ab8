// The setup table: one row per database experiment, CPU, setup and settings.
#include "builder.hpp"

#include "text.hpp"

namespace benchlog::report::detail {

namespace {

std::string cpu_summary( const std::string& cpuinfo )
{
   std::map< std::string, std::string > fields;
   std::string first;
   std::size_t start = 0;
   while( start < cpuinfo.size() ) {
      const std::size_t end = std::min( cpuinfo.find( '\n', start ), cpuinfo.size() );
      std::string line = cpuinfo.substr( start, end - start );
      start = end + 1;
      line.erase( 0, std::min( line.find_first_not_of( " \t" ), line.size() ) );
      if( first.empty() && !line.empty() ) {
         first = line;
      }
      const std::size_t colon = line.find( ':' );
      if( colon == std::string::npos ) {
         continue;
      }
      const std::size_t value = line.find_first_not_of( " \t", colon + 1 );
      if( value != std::string::npos ) {
         fields.emplace( line.substr( 0, colon ), line.substr( value ) );
      }
   }
   std::string out;
   if( fields.count( "Model name" ) > 0 ) {
      out = fields[ "Model name" ];
   }
   else if( fields.count( "machdep.cpu.brand_string" ) > 0 ) {
      out = fields[ "machdep.cpu.brand_string" ];
   }
   else if( fields.count( "Vendor ID" ) > 0 || fields.count( "Architecture" ) > 0 ) {
      out = fields[ "Vendor ID" ] + ( fields.count( "Vendor ID" ) > 0 && fields.count( "Architecture" ) > 0 ? " " : "" ) + fields[ "Architecture" ];
   }
   else {
      return first;
   }
   if( fields.count( "CPU(s)" ) > 0 ) {
      out += ", " + fields[ "CPU(s)" ] + " CPUs";
   }
   return out;
}

std::string block( const std::string& text )
{
   if( text.size() <= max_block_chars ) {
      return "<pre>" + h( text ) + "</pre>";
   }
   return "<pre>" + h( text.substr( 0, max_block_chars ) ) + "</pre><p class=\"note\">(first " + std::to_string( max_block_chars ) + " of " + std::to_string( text.size() ) + " bytes)</p>";
}

}  // namespace

void report_builder::write_setup( const problem& p )
{
   const auto& columns = m_db.experiment_columns;
   const auto column_index = [ & ]( const std::string& name ) -> std::ptrdiff_t {
      const auto it = std::find( columns.begin(), columns.end(), name );
      return it == columns.end() ? -1 : it - columns.begin();
   };
   struct shown_column {
      std::string header;
      std::ptrdiff_t index;
   };
   std::vector< shown_column > shown;
   for( const auto& [ name, header ] : std::vector< std::pair< std::string, std::string > >{ { "id", "id" }, { "version", "version" }, { "hostname", "host" }, { "date", "date" }, { "timelimit", "time limit (s)" }, { "memorylimit", "memory limit (MB)" }, { "runcount", "runs per planner" }, { "totaltime", "total time (s)" }, { "seed", "seed" } } ) {
      const auto i = column_index( name );
      if( i >= 0 ) {
         shown.push_back( { header, i } );
      }
   }
   for( const auto& parameter : m_db.parameter_columns ) {
      shown.push_back( { attribute_label( parameter ), column_index( parameter ) } );
   }
   const auto cpu = column_index( "cpuinfo" );
   const auto setup = column_index( "setup" );
   m_out += "<h3>Setup</h3>\n";
   if( !m_db.parameter_columns.empty() ) {
      m_out += "<p class=\"note\">Experiment parameters: the columns after the 12 fixed ones (" + h( [ & ] {
         std::string list;
         for( const auto& c : m_db.parameter_columns ) {
            list += ( list.empty() ? "" : ", " ) + attribute_label( c );
         }
         return list;
      }() ) + ").</p>\n";
   }
   m_out += "<div style=\"overflow-x:auto\"><table class=\"setup\">\n<thead><tr>";
   for( const auto& c : shown ) {
      m_out += "<th>" + h( c.header ) + "</th>";
   }
   m_out += cpu >= 0 ? "<th>CPU</th>" : "";
   m_out += "</tr></thead>\n<tbody>\n";
   for( auto e : p.experiments ) {
      const auto& x = m_db.experiments[ e ];
      m_out += "<tr>";
      for( const auto& c : shown ) {
         const auto& cell = x.cells[ static_cast< std::size_t >( c.index ) ];
         m_out += "<td>" + ( cell ? h( truncate( *cell, 200 ) ) : std::string( "<span class=\"note\">NULL</span>" ) ) + "</td>";
      }
      if( cpu >= 0 ) {
         const auto& cell = x.cells[ static_cast< std::size_t >( cpu ) ];
         m_out += "<td>" + ( cell ? h( truncate( cpu_summary( *cell ), 80 ) ) : std::string( "<span class=\"note\">NULL</span>" ) ) + "</td>";
      }
      m_out += "</tr>\n";
   }
   m_out += "</tbody>\n</table></div>\n";
   // Long texts collapsed; identical ones shown once.
   std::set< std::string > seen;
   for( auto e : p.experiments ) {
      const auto& x = m_db.experiments[ e ];
      for( const auto& [ index, what ] : { std::pair( cpu, "CPU information" ), std::pair( setup, "planning setup" ) } ) {
         if( index < 0 || !x.cells[ static_cast< std::size_t >( index ) ] || x.cells[ static_cast< std::size_t >( index ) ]->empty() ) {
            continue;
         }
         const auto& text = *x.cells[ static_cast< std::size_t >( index ) ];
         if( !seen.insert( std::string( what ) + '\n' + text ).second ) {
            continue;
         }
         m_out += "<details><summary>" + std::string( what ) + ( p.experiments.size() > 1 ? " (experiment " + std::to_string( x.id ) + ")" : "" ) + "</summary>" + block( text ) + "</details>\n";
      }
   }
   std::string settings;
   for( auto planner : p.planners ) {
      const auto& info = m_db.planners[ planner ];
      for( const auto& s : info.settings ) {
         // The reference reader stores "name = value\n;" per parameter.
         std::string text;
         for( std::size_t i = 0; i < s.size(); ++i ) {
            if( s[ i ] == '\n' && i + 1 < s.size() && s[ i + 1 ] == ';' ) {
               text += '\n';
               ++i;
               continue;
            }
            text += s[ i ];
         }
         settings += "<h4>" + h( info.label ) + "</h4>" + block( text );
      }
   }
   if( !settings.empty() ) {
      m_out += "<details><summary>planner settings</summary>" + settings + "</details>\n";
   }
}


}  // namespace benchlog::report::detail
