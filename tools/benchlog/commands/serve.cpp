// benchlog serve DB [--host 127.0.0.1] [--port 8080] [--upload-limit 100MB] [--idle-timeout 30min] [--threads 32] [--quiet] [--log-requests]
// The interactive viewer (docs/serve-api.md): parses the arguments, starts the
// server of benchlog::serve, prints its URL and serves until SIGINT or SIGTERM.
#ifdef BENCHLOG_HAVE_SERVE
#include <CLI/CLI.hpp>
#include <signal.h>

#include <ostream>
#include <thread>

#include "benchlog/serve.hpp"
#include "command.hpp"

namespace benchlog::cli {

namespace {

int serve_command( const std::vector< std::string >& args, std::ostream& out, std::ostream& err )
{
   CLI::App app( "Serve a benchmark database as an interactive page (Planner Arena's plots, downloads, uploads)", "benchlog serve" );
   serve::server_options o;
   std::string upload_limit = "100MB";
   std::string idle_timeout = "30min";
   app.add_option( "database", o.database, "An SQLite database (opened read-only) or a postgresql:// URI" )->required();
   app.add_option( "--host", o.host, "Address to listen on (default 127.0.0.1: this machine only)" );
   app.add_option( "--port", o.port, "Port (default 8080; 0: any free port)" )->check( CLI::Range( 0, 65535 ) );
   app.add_option( "--upload-limit", upload_limit, "Largest upload (default 100MB)" );
   app.add_option( "--idle-timeout", idle_timeout, "An upload is removed after this time without use (default 30min)" );
   app.add_option( "--threads", o.threads, "Connections served at once (default 32)" )->check( CLI::Range( 1, 256 ) );
   app.add_flag( "--quiet", o.quiet, "Print nothing but errors (not even the URL)" );
   app.add_flag( "--log-requests", o.log_requests, "One line per request on standard output" );
   if( const int rc = parse_arguments( app, args, out, err ); rc >= 0 ) {
      return rc;
   }
   try {
      o.upload_limit = serve::parse_size( upload_limit );
      o.idle_timeout_s = serve::parse_duration( idle_timeout );
   }
   catch( const std::invalid_argument& e ) {
      err << "benchlog serve: error: " << e.what() << "\n";
      return exit_usage;
   }
   // SIGINT and SIGTERM end the server cleanly (uploads removed): a thread waits for them.
   sigset_t signals;
   sigemptyset( &signals );
   sigaddset( &signals, SIGINT );
   sigaddset( &signals, SIGTERM );
   pthread_sigmask( SIG_BLOCK, &signals, nullptr );
   try {
      serve::server s( o, out, err );
      if( !o.quiet ) {
         out << "benchlog serve: " << o.database << " at " << s.url() << "\n" << std::flush;
      }
      std::thread waiter( [ & ] {
         int sig = 0;
         sigwait( &signals, &sig );
         s.stop();
      } );
      s.run();
      pthread_kill( waiter.native_handle(), SIGTERM );
      waiter.join();
   }
   catch( const serve::serve_error& e ) {   // "DB: error: ..." rather than the command's name
      return print_error( o.database, e, err );
   }
   return exit_ok;
}

}  // namespace

BENCHLOG_COMMAND( "serve", "Explore a benchmark database in the browser (plots, downloads, uploads)", serve_command );

}  // namespace benchlog::cli
#endif
