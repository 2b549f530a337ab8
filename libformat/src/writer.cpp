#include "benchlog/writer.hpp"

#include <algorithm>
#include <ostream>
#include <sstream>

namespace benchlog {

namespace {

class line_writer {
public:
   line_writer( std::ostream& out, const layout& lines, const write_options& options )
      : m_out( out ), m_eol( !options.keep_layout ? "\n" : lines.cr ? "\r" : lines.crlf ? "\r\n" : "\n" ) {}

   std::ostream& out() { return m_out; }
   void end() { m_out << m_eol; }
   void line( const std::string& a ) { m_out << a << m_eol; }
   void line( const std::string& a, const char* b ) { m_out << a << b << m_eol; }
   void count( const count_line& c ) { m_out << c.count << ' ' << c.words << m_eol; }
   void block( const multi_line_block& b )
   {
      m_out << "<<<|" << m_eol;
      if( m_eol[ 0 ] == '\r' && m_eol[ 1 ] == '\0' ) {
         // The block's text was read with its lone CRs as LFs.
         std::string text = b.text;
         std::replace( text.begin(), text.end(), '\n', '\r' );
         m_out << text;
      }
      else {
         m_out << b.text;
      }
      m_out << "|>>>" << m_eol;
   }
   void property( const property_decl& p )
   {
      m_out << p.name;
      if( !p.type.empty() ) {
         m_out << ' ' << p.type;
      }
      m_out << m_eol;
   }
   const char* eol() const { return m_eol; }

private:
   std::ostream& m_out;
   const char* m_eol;
};

void write_preamble( line_writer& w, const preamble& pre )
{
   auto& out = w.out();
   if( pre.library ) {
      out << pre.library->value << " version";
      if( pre.version ) {
         out << ' ' << pre.version->value;
      }
      w.end();
   }
   for( const auto& m : pre.metadata ) {
      w.line( m.text );
   }
   out << "Experiment " << pre.experiment.value;
   w.end();
   if( pre.experiment_property_count ) {
      w.count( *pre.experiment_property_count );
   }
   for( const auto& p : pre.experiment_properties ) {
      out << p.name;
      if( !p.type.empty() ) {
         out << ' ' << p.type;
      }
      out << " = " << p.value;
      w.end();
   }
   out << "Running on " << pre.hostname.value;
   w.end();
   out << "Starting at " << pre.date.value;
   w.end();
   if( pre.goal_name ) {
      out << "Goal name " << pre.goal_name->value;
      w.end();
   }
   if( pre.start_name ) {
      out << "Start name " << pre.start_name->value;
      w.end();
   }
   if( pre.setup ) {
      w.block( *pre.setup );
   }
   if( pre.cpuinfo ) {
      w.block( *pre.cpuinfo );
   }
   if( pre.seed ) {
      w.line( pre.seed->value, " is the random seed" );
   }
   w.line( pre.time_limit.value, " seconds per run" );
   if( pre.memory_limit ) {
      w.line( pre.memory_limit->value, " MB per run" );
   }
   if( pre.run_count ) {
      w.line( pre.run_count->value, " runs per planner" );
   }
   w.line( pre.total_time.value, " seconds spent to collect the data" );
   if( pre.enum_count ) {
      w.count( *pre.enum_count );
   }
   for( const auto& e : pre.enums ) {
      out << e.name;
      for( const auto& v : e.values ) {
         out << '|' << v;
      }
      w.end();
   }
   w.count( pre.planner_count );
}

void write_planner_header( line_writer& w, const planner_header& h )
{
   auto& out = w.out();
   w.line( h.name.value );
   w.count( h.common_count );
   for( const auto& c : h.common ) {
      out << c.name << " = " << c.value;
      w.end();
   }
   w.count( h.property_count );
   for( const auto& prop : h.properties ) {
      w.property( prop );
   }
   w.count( h.run_count );
}

template< typename Values >
void write_run( line_writer& w, const Values& values, bool trailing )
{
   auto& out = w.out();
   for( std::size_t k = 0; k < values.size(); ++k ) {
      out << values[ k ];
      if( trailing || k + 1 < values.size() ) {
         out << "; ";
      }
   }
   w.end();
}

void write_progress_header( line_writer& w, const progress_header& h )
{
   w.count( h.property_count );
   for( const auto& prop : h.properties ) {
      w.property( prop );
   }
   w.count( h.run_count );
}

template< typename Samples >
void write_progress_run( line_writer& w, const Samples& samples )
{
   auto& out = w.out();
   for( const auto& sample : samples ) {
      for( const auto& v : sample ) {
         out << v << ',';
      }
      out << ';';
   }
   w.end();
}

void write_planner( line_writer& w, const planner& p, const write_options& options )
{
   write_planner_header( w, p.header );
   for( const auto& r : p.runs ) {
      write_run( w, r.values, r.trailing_separator || !options.keep_layout );
   }
   if( p.progress ) {
      write_progress_header( w, p.progress->header );
      for( const auto& r : p.progress->runs ) {
         write_progress_run( w, r.samples );
      }
   }
   w.out() << '.';
}

}  // namespace

void write_log( const document& doc, std::ostream& out, const write_options& options )
{
   line_writer w( out, doc.lines, options );
   write_preamble( w, doc.pre );
   for( std::size_t k = 0; k < doc.planners.size(); ++k ) {
      write_planner( w, doc.planners[ k ], options );
      const bool last = k + 1 == doc.planners.size();
      if( !last || doc.lines.final_newline || !options.keep_layout ) {
         w.end();
      }
   }
}

struct log_events_writer::impl {
   impl( std::ostream& out, const write_options& options ) : w( out, layout{}, options ), keep_layout( options.keep_layout ) {}
   line_writer w;
   bool keep_layout;
   bool planners = false;   // a planner was written: the next starts on a new line
};

log_events_writer::log_events_writer( std::ostream& out, const write_options& options ) : m( std::make_unique< impl >( out, options ) ) {}
log_events_writer::~log_events_writer() = default;

void log_events_writer::on_preamble( const preamble& pre, dialect /*detected*/ )
{
   write_preamble( m->w, pre );
   m->planners = false;
}

void log_events_writer::on_planner_begin( const planner_header& header )
{
   if( m->planners ) {
      m->w.end();
   }
   m->planners = true;
   write_planner_header( m->w, header );
}

void log_events_writer::on_run( const run_view& row )
{
   write_run( m->w, *row.cells, row.trailing_separator || !m->keep_layout );
}

void log_events_writer::on_progress_begin( const progress_header& header )
{
   write_progress_header( m->w, header );
}

void log_events_writer::on_progress_run( const progress_run_view& row )
{
   write_progress_run( m->w, *row.samples );
}

void log_events_writer::on_planner_end( const position& /*dot*/ )
{
   m->w.out() << '.';
}

void log_events_writer::on_end( const layout& lines )
{
   if( m->planners && ( lines.final_newline || !m->keep_layout ) ) {
      m->w.end();
   }
}

std::string to_log_string( const document& doc, const write_options& options )
{
   std::ostringstream out;
   write_log( doc, out, options );
   return out.str();
}

}  // namespace benchlog
