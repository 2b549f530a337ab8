// The HTTP side of benchlog serve (cpp-httplib): routes, sessions, uploads, limits.
#include <fcntl.h>
#include <httplib.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <thread>

#include "assets.hpp"
#include "benchlog/serve.hpp"
#include "benchlog/sqlite.hpp"
#include "benchlog/storage.hpp"
#include "store.hpp"
#include "text.hpp"
#include "views.hpp"

namespace benchlog::serve {

using json = nlohmann::json;
using clock_type = std::chrono::steady_clock;

namespace {

std::string dump( const json& j )
{
   // Invalid UTF-8 from a database becomes U+FFFD rather than an exception.
   return j.dump( -1, ' ', false, json::error_handler_t::replace );
}

// The one mapping of benchlog::error's kinds to HTTP statuses: what the request
// names or sends is at fault (400), or the machine is (503).
int http_status( const benchlog::error& e ) noexcept
{
   return e.error_kind() == benchlog::error::kind::io ? 503 : 400;
}

void send_error( httplib::Response& res, int status, const std::string& message )
{
   res.status = status;
   res.set_content( dump( json{ { "error", message } } ), "application/json" );
}

// 128 random bits as 32 hex digits, from the kernel.
std::string random_token()
{
   unsigned char bytes[ 16 ];
   const int fd = ::open( "/dev/urandom", O_RDONLY | O_CLOEXEC );
   if( fd < 0 || ::read( fd, bytes, sizeof( bytes ) ) != static_cast< ssize_t >( sizeof( bytes ) ) ) {
      if( fd >= 0 ) {
         ::close( fd );
      }
      throw std::runtime_error( "cannot read /dev/urandom" );
   }
   ::close( fd );
   static const char* const hex = "0123456789abcdef";
   std::string out;
   for( unsigned char b : bytes ) {
      out += hex[ b >> 4 ];
      out += hex[ b & 15 ];
   }
   return out;
}

bool is_token( const std::string& s )
{
   return s.size() == 32 && s.find_first_not_of( "0123456789abcdef" ) == std::string::npos;
}

std::string cookie_session( const httplib::Request& req )
{
   const std::string cookies = req.get_header_value( "Cookie" );
   std::size_t at = 0;
   while( ( at = cookies.find( "benchlog_session=", at ) ) != std::string::npos ) {
      if( at == 0 || cookies[ at - 1 ] == ' ' || cookies[ at - 1 ] == ';' ) {
         const std::string value = cookies.substr( at + 17, 32 );
         if( is_token( value ) ) {
            return value;
         }
      }
      at += 17;
   }
   return {};
}

std::string content_type_of( const std::string& name )
{
   const auto dot = name.rfind( '.' );
   const std::string ext = dot == std::string::npos ? "" : name.substr( dot + 1 );
   if( ext == "html" ) return "text/html; charset=utf-8";
   if( ext == "js" ) return "text/javascript; charset=utf-8";
   if( ext == "css" ) return "text/css; charset=utf-8";
   if( ext == "svg" ) return "image/svg+xml";
   if( ext == "png" ) return "image/png";
   if( ext == "json" ) return "application/json";
   return "application/octet-stream";
}

std::string format_bytes( std::uint64_t b )
{
   if( b >= ( 1u << 20 ) && b % ( 1u << 20 ) == 0 ) {
      return std::to_string( b >> 20 ) + " MB (" + std::to_string( b ) + " bytes)";
   }
   if( b >= 1024 && b % 1024 == 0 ) {
      return std::to_string( b >> 10 ) + " KB (" + std::to_string( b ) + " bytes)";
   }
   return std::to_string( b ) + " bytes";
}

}  // namespace

std::uint64_t parse_size( const std::string& text )
{
   std::size_t used = 0;
   double v = 0;
   try {
      v = std::stod( text, &used );
   }
   catch( const std::exception& ) {
      throw std::invalid_argument( "not a size: " + text );
   }
   std::string unit = text.substr( used );
   for( auto& c : unit ) {
      c = static_cast< char >( std::toupper( static_cast< unsigned char >( c ) ) );
   }
   double factor = 1;
   if( unit == "" || unit == "B" ) factor = 1;
   else if( unit == "K" || unit == "KB" || unit == "KIB" ) factor = 1024;
   else if( unit == "M" || unit == "MB" || unit == "MIB" ) factor = 1024.0 * 1024;
   else if( unit == "G" || unit == "GB" || unit == "GIB" ) factor = 1024.0 * 1024 * 1024;
   else throw std::invalid_argument( "not a size: " + text + " (a number with B, KB, MB or GB)" );
   if( !( v >= 0 ) || v * factor > 1e15 ) {
      throw std::invalid_argument( "not a size: " + text );
   }
   return static_cast< std::uint64_t >( v * factor );
}

unsigned parse_duration( const std::string& text )
{
   std::size_t used = 0;
   double v = 0;
   try {
      v = std::stod( text, &used );
   }
   catch( const std::exception& ) {
      throw std::invalid_argument( "not a duration: " + text );
   }
   const std::string unit = text.substr( used );
   double factor = 1;
   if( unit == "" || unit == "s" ) factor = 1;
   else if( unit == "min" || unit == "m" ) factor = 60;
   else if( unit == "h" ) factor = 3600;
   else throw std::invalid_argument( "not a duration: " + text + " (a number with s, min or h)" );
   if( !( v > 0 ) || v * factor > 1e8 ) {
      throw std::invalid_argument( "not a duration: " + text );
   }
   return static_cast< unsigned >( v * factor );
}

struct server::state {
   server_options options;
   std::ostream& out;
   std::ostream& err;
   std::shared_ptr< detail::store > main;
   httplib::Server http;
   int port = 0;
   std::filesystem::path temp;   // private (0700) directory of the uploads

   struct upload {
      std::filesystem::path dir;
      std::shared_ptr< detail::store > db;
      std::string name;
   };
   struct session {
      std::map< std::string, upload > uploads;
      clock_type::time_point used;
   };
   std::mutex sessions_mutex;
   std::map< std::string, session > sessions;
   std::thread janitor;
   std::mutex janitor_mutex;
   std::condition_variable janitor_wake;
   bool stopping = false;

   state( const server_options& o, std::ostream& out_, std::ostream& err_ ) : options( o ), out( out_ ), err( err_ ) {}

   detail::limits upload_limits() const
   {
      detail::limits l;
      // A merged database may be larger than its logs' text; a .db upload is its own size.
      l.max_bytes = options.upload_limit * 4 + ( 64u << 20 );
      l.query_ms = 10000;
      return l;
   }

   // The database of a request: the served one, or an upload of this visitor's session.
   std::shared_ptr< detail::store > database_for( const httplib::Request& req )
   {
      if( !req.has_param( "db" ) || req.get_param_value( "db" ).empty() ) {
         return main;
      }
      const std::string token = req.get_param_value( "db" );
      const std::string s = cookie_session( req );
      std::lock_guard< std::mutex > lock( sessions_mutex );
      const auto it = sessions.find( s );
      if( s.empty() || it == sessions.end() || it->second.uploads.count( token ) == 0 ) {
         throw std::out_of_range( "no uploaded database " + token.substr( 0, 40 ) + " in this session (uploads are removed after " + std::to_string( options.idle_timeout_s / 60 ) + " minutes without use)" );
      }
      it->second.used = clock_type::now();
      return it->second.uploads.at( token ).db;
   }

   void remove_idle()
   {
      std::vector< std::filesystem::path > dirs;
      {
         std::lock_guard< std::mutex > lock( sessions_mutex );
         const auto limit = clock_type::now() - std::chrono::seconds( options.idle_timeout_s );
         for( auto it = sessions.begin(); it != sessions.end(); ) {
            if( it->second.used < limit ) {
               for( auto& [ t, u ] : it->second.uploads ) {
                  dirs.push_back( u.dir );
               }
               it = sessions.erase( it );
            }
            else {
               ++it;
            }
         }
      }
      for( const auto& d : dirs ) {
         std::error_code ec;
         std::filesystem::remove_all( d, ec );
      }
   }

   json info( detail::store& db, bool is_upload, const std::string& name );
   void handle_upload( const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader );
   void routes();
};

json server::state::info( detail::store& db, bool is_upload, const std::string& name )
{
   db.refresh();
   const auto cat = db.get_catalog();
   json j;
   j[ "database" ] = { { "name", name }, { "kind", db.postgresql() ? "postgresql" : "sqlite" }, { "upload", is_upload } };
   j[ "limits" ] = { { "upload_bytes", options.upload_limit }, { "idle_timeout_s", options.idle_timeout_s } };
   std::map< std::size_t, std::string > problem_of;
   json problems = json::array();
   for( const auto& p : cat->problems ) {
      json ids = json::array();
      for( auto e : p.experiments ) {
         ids.push_back( cat->experiments[ e ].id );
         problem_of[ e ] = p.label;
      }
      problems.push_back( { { "label", p.label }, { "experiment_ids", ids } } );
   }
   json experiments = json::array();
   std::map< std::string, std::set< std::string > > experiment_values;
   for( std::size_t i = 0; i < cat->experiments.size(); ++i ) {
      const auto& e = cat->experiments[ i ];
      json params = json::object();
      for( std::size_t k = 0; k < cat->parameter_columns.size(); ++k ) {
         if( e.parameters[ k ] ) {
            params[ cat->parameter_columns[ k ] ] = *e.parameters[ k ];
            experiment_values[ cat->parameter_columns[ k ] ].insert( *e.parameters[ k ] );
         }
      }
      const auto number = []( double v ) { return std::isfinite( v ) ? json( v ) : json(); };
      experiments.push_back( { { "id", e.id }, { "label", problem_of[ i ] }, { "name", e.name }, { "version", e.version }, { "timelimit", number( e.timelimit ) }, { "memorylimit", number( e.memorylimit ) }, { "hostname", e.hostname }, { "cpuinfo", e.cpuinfo }, { "date", e.date }, { "runcount", e.runcount }, { "parameters", params } } );
   }
   json attributes = json::array();
   for( const auto& a : cat->attributes ) {
      json labels = json::object();
      for( const auto& [ v, l ] : a.labels ) {
         labels[ std::to_string( v ) ] = l;
      }
      attributes.push_back( { { "name", a.name }, { "kind", detail::kind_name( a.kind ) }, { "labels", labels } } );
   }
   json planners = json::array();
   std::map< std::string, std::set< std::string > > planner_values;
   for( const auto& p : cat->planners ) {
      json params = json::object();
      for( const auto& s : p.settings ) {
         for( const auto& [ k, v ] : s ) {
            if( !params.contains( k ) ) {
               params[ k ] = v;
            }
            planner_values[ k ].insert( v );
         }
      }
      planners.push_back( { { "label", p.label }, { "name", p.names.empty() ? p.label : p.names.front() }, { "config_ids", p.config_ids }, { "parameters", params } } );
   }
   const auto values_of = []( const std::map< std::string, std::set< std::string > >& m ) {
      json list = json::array();
      for( const auto& [ parameter, values ] : m ) {
         std::vector< std::string > v( values.begin(), values.end() );
         std::sort( v.begin(), v.end(), detail::version_less );
         list.push_back( { { "name", parameter }, { "values", v } } );
      }
      return list;
   };
   j[ "experiments" ] = experiments;
   j[ "problems" ] = problems;
   j[ "attributes" ] = attributes;
   j[ "planners" ] = planners;
   j[ "experiment_parameters" ] = values_of( experiment_values );
   j[ "planner_parameters" ] = values_of( planner_values );
   j[ "versions" ] = cat->versions;
   j[ "progress_attributes" ] = cat->progress_columns;
   return j;
}

void server::state::handle_upload( const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader )
{
   if( !req.is_multipart_form_data() ) {
      send_error( res, 400, "an upload is multipart/form-data with the files in the field \"files\"" );
      return;
   }
   std::error_code ec;
   std::string dir_template = ( temp / "upload-XXXXXX" ).string();
   if( ::mkdtemp( dir_template.data() ) == nullptr ) {
      send_error( res, 500, "cannot create a directory for the upload" );
      return;
   }
   const std::filesystem::path dir = dir_template;
   struct guard {
      std::filesystem::path dir;
      bool keep = false;
      ~guard()
      {
         if( !keep ) {
            std::error_code e;
            std::filesystem::remove_all( dir, e );
         }
      }
   } cleanup{ dir };

   std::vector< std::string > logs;
   std::vector< std::string > names;
   std::string database;
   std::string problem;
   std::uint64_t total = 0;
   bool too_large = false;
   std::ofstream file;
   const bool ok = reader(
      [ & ]( const httplib::MultipartFormData& part ) {
         if( file.is_open() ) {
            file.close();
         }
         if( part.name != "files" ) {
            problem = "unknown form field \"" + part.name.substr( 0, 60 ) + "\": the files go in the field \"files\"";
            return false;
         }
         std::string lower = part.filename;
         for( auto& c : lower ) {
            c = static_cast< char >( std::tolower( static_cast< unsigned char >( c ) ) );
         }
         const auto ends = [ & ]( const char* s ) { const std::string x = s; return lower.size() >= x.size() && lower.compare( lower.size() - x.size(), x.size(), x ) == 0; };
         // Names on disk are ours; the visitor's file name is only shown.
         std::filesystem::path path;
         if( ends( ".db" ) || ends( ".sqlite" ) || ends( ".sqlite3" ) ) {
            if( !database.empty() || !logs.empty() ) {
               problem = "upload one .db file, or any number of .log files";
               return false;
            }
            database = ( dir / "upload.db" ).string();
            path = database;
         }
         else if( ends( ".log" ) || ends( ".txt" ) ) {
            if( !database.empty() ) {
               problem = "upload one .db file, or any number of .log files";
               return false;
            }
            path = dir / ( std::to_string( logs.size() ) + ".log" );
            logs.push_back( path.string() );
         }
         else {
            problem = "\"" + part.filename.substr( 0, 80 ) + "\" is neither a .db nor a .log file";
            return false;
         }
         names.push_back( part.filename );
         file.open( path, std::ios::binary | std::ios::trunc );
         return file.good();
      },
      [ & ]( const char* data, std::size_t length ) {
         total += length;
         if( total > options.upload_limit ) {
            too_large = true;
            return false;
         }
         file.write( data, static_cast< std::streamsize >( length ) );
         return file.good();
      } );
   if( file.is_open() ) {
      file.close();
   }
   if( too_large ) {
      send_error( res, 413, "the upload is larger than the limit of " + format_bytes( options.upload_limit ) + " (benchlog serve --upload-limit)" );
      return;
   }
   if( !problem.empty() ) {
      send_error( res, 400, problem );
      return;
   }
   if( !ok ) {
      send_error( res, 400, "the upload was cut off" );
      return;
   }
   if( database.empty() && logs.empty() ) {
      send_error( res, 400, "no files in the upload (field \"files\")" );
      return;
   }
   json merged = json::array();
   if( database.empty() ) {
      // The logs merged with benchlog merge's code into a database of this visitor's own.
      database = ( dir / "merged.db" ).string();
      try {
         sqlite::connection c( database );
         sqlite::backend b( c );
         b.begin();
         b.ensure_schema();
         b.commit();
         storage::merge_options mo;
         mo.jobs = 1;
         const auto summary = storage::merge_logs( b, logs, mo );
         for( std::size_t i = 0; i < summary.logs.size(); ++i ) {
            const auto& l = summary.logs[ i ];
            json entry = { { "file", names[ i ] }, { "outcome", l.outcome == storage::log_outcome::merged ? "merged" : l.outcome == storage::log_outcome::duplicate ? "duplicate" : "rejected" }, { "runs", l.runs } };
            if( const auto* d = l.first_error() ) {
               entry[ "error" ] = d->message;
            }
            merged.push_back( entry );
         }
         if( summary.merged == 0 ) {
            std::string why = summary.database_failed ? summary.database_error : "";
            for( std::size_t i = 0; why.empty() && i < summary.logs.size(); ++i ) {
               if( const auto* d = summary.logs[ i ].first_error() ) {
                  why = names[ i ] + ": " + d->message;
               }
            }
            res.status = 400;
            res.set_content( dump( json{ { "error", "no log could be merged" + ( why.empty() ? std::string() : ": " + why ) }, { "logs", merged } } ), "application/json" );
            return;
         }
      }
      catch( const std::exception& e ) {
         send_error( res, 400, std::string( "the logs could not be merged: " ) + e.what() );
         return;
      }
   }
   std::shared_ptr< detail::store > db;
   try {
      db = std::make_shared< detail::store >( database, upload_limits(), true );
   }
   catch( const detail::store_error& e ) {
      send_error( res, 400, std::string( "the uploaded database cannot be used: " ) + e.what() );
      return;
   }
   std::string visitor = cookie_session( req );
   const std::string token = random_token();
   {
      std::lock_guard< std::mutex > lock( sessions_mutex );
      if( visitor.empty() || sessions.count( visitor ) == 0 ) {
         visitor = random_token();
      }
      auto& s = sessions[ visitor ];
      s.used = clock_type::now();
      s.uploads[ token ] = upload{ dir, db, names.size() == 1 ? names.front() : std::to_string( names.size() ) + " logs" };
   }
   cleanup.keep = true;
   res.set_header( "Set-Cookie", "benchlog_session=" + visitor + "; Path=/; HttpOnly; SameSite=Strict" );
   res.set_content( dump( json{ { "db", token }, { "name", names.size() == 1 ? names.front() : std::to_string( names.size() ) + " logs" }, { "logs", merged } } ), "application/json" );
}

void server::state::routes()
{
   http.Get( "/", [ this ]( const httplib::Request&, httplib::Response& res ) {
      const auto* a = detail::find_asset( "index.html" );
      if( a == nullptr ) {
         res.set_content( "<!doctype html><title>benchlog serve</title><p>The page was not built into this binary; the API is at /api/info.", "text/html; charset=utf-8" );
         return;
      }
      res.set_content( reinterpret_cast< const char* >( a->data ), a->size, "text/html; charset=utf-8" );
   } );
   http.Get( R"(/static/([A-Za-z0-9_.-]+))", [ this ]( const httplib::Request& req, httplib::Response& res ) {
      const std::string name = req.matches[ 1 ];
      const auto* a = detail::find_asset( name );
      if( a == nullptr || name == "index.html" ) {
         send_error( res, 404, "no such file" );
         return;
      }
      res.set_content( reinterpret_cast< const char* >( a->data ), a->size, content_type_of( name ).c_str() );
   } );
   http.Get( "/api/info", [ this ]( const httplib::Request& req, httplib::Response& res ) {
      const auto db = database_for( req );
      std::string name = db == main ? std::filesystem::path( options.database ).filename().string() : "upload";
      if( db != main ) {
         std::lock_guard< std::mutex > lock( sessions_mutex );
         const auto s = sessions.find( cookie_session( req ) );
         if( s != sessions.end() ) {
            name = s->second.uploads.at( req.get_param_value( "db" ) ).name;
         }
      }
      else if( db->postgresql() ) {
         name = "PostgreSQL";
      }
      res.set_content( dump( info( *db, db != main, name ) ), "application/json" );
   } );
   http.Get( R"(/api/plot/([a-z]+)\.([a-z]+))", [ this ]( const httplib::Request& req, httplib::Response& res ) {
      const auto db = database_for( req );
      detail::parameters p;
      for( const auto& [ k, v ] : req.params ) {
         p.emplace( k, v );
      }
      const auto d = detail::render( *db, p, req.matches[ 1 ], req.matches[ 2 ] );
      res.set_content( d.body, d.content_type.c_str() );
      if( req.has_param( "download" ) ) {
         res.set_header( "Content-Disposition", "attachment; filename=\"" + d.filename + "\"" );
      }
   } );
   http.Post( "/api/upload", [ this ]( const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader ) { handle_upload( req, res, reader ); } );

   http.set_exception_handler( [ this ]( const httplib::Request&, httplib::Response& res, std::exception_ptr ep ) {
      try {
         std::rethrow_exception( ep );
      }
      catch( const benchlog::error& e ) {   // bad_request (usage), store_error (invalid or io)
         send_error( res, http_status( e ), e.what() );
      }
      catch( const std::out_of_range& e ) {
         send_error( res, 404, e.what() );
      }
      catch( const std::exception& e ) {
         if( !options.quiet ) {
            err << "benchlog serve: " << e.what() << "\n";
         }
         send_error( res, 500, e.what() );
      }
   } );
   http.set_error_handler( [ this ]( const httplib::Request&, httplib::Response& res ) {
      if( !res.body.empty() ) {
         return;
      }
      if( res.status == 413 ) {
         send_error( res, 413, "the upload is larger than the limit of " + format_bytes( options.upload_limit ) + " (benchlog serve --upload-limit)" );
      }
      else if( res.status == 404 ) {
         send_error( res, 404, "no such page" );
      }
      else {
         send_error( res, res.status, "HTTP " + std::to_string( res.status ) );
      }
   } );
   // Before the body is read: a body announced larger than the limit is refused at
   // once, and a request with very many headers too (cpp-httplib limits each header
   // line to 8 KB but not their number).
   http.set_pre_routing_handler( [ this ]( const httplib::Request& req, httplib::Response& res ) {
      if( req.headers.size() > 100 ) {
         send_error( res, 431, "more than 100 request headers" );
         res.set_header( "Connection", "close" );
         return httplib::Server::HandlerResponse::Handled;
      }
      const std::string length = req.get_header_value( "Content-Length" );
      if( !length.empty() && ( length.size() > 15 || std::stoull( "0" + length.substr( 0, length.find_first_not_of( "0123456789" ) ) ) > options.upload_limit + ( 1u << 20 ) ) ) {
         send_error( res, 413, "the upload is larger than the limit of " + format_bytes( options.upload_limit ) + " (benchlog serve --upload-limit)" );
         res.set_header( "Connection", "close" );
         return httplib::Server::HandlerResponse::Handled;
      }
      return httplib::Server::HandlerResponse::Unhandled;
   } );
   http.set_post_routing_handler( []( const httplib::Request& req, httplib::Response& res ) {
      res.set_header( "X-Content-Type-Options", "nosniff" );
      res.set_header( "Referrer-Policy", "no-referrer" );
      res.set_header( "X-Frame-Options", "DENY" );
      res.set_header( "Content-Security-Policy", "default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'; object-src 'none'; frame-ancestors 'none'; base-uri 'none'; form-action 'self'" );
      if( req.path.rfind( "/api/", 0 ) == 0 ) {
         res.set_header( "Cache-Control", "no-store" );
      }
   } );
   if( options.log_requests ) {
      http.set_logger( [ this ]( const httplib::Request& req, const httplib::Response& res ) { out << req.method << " " << req.path << " " << res.status << "\n" << std::flush; } );
   }
}

server::server( const server_options& options, std::ostream& out, std::ostream& err ) : m( std::make_unique< state >( options, out, err ) )
{
   detail::limits l;
   l.query_ms = 60000;
   try {
      m->main = std::make_shared< detail::store >( options.database, l, false );
   }
   catch( const detail::store_error& e ) {
      throw serve_error( e.error_kind(), e.what() );
   }
   std::error_code ec;
   const auto base = std::filesystem::temp_directory_path( ec );
   std::string t = ( ( ec ? std::filesystem::path( "/tmp" ) : base ) / "benchlog-serve-XXXXXX" ).string();
   if( ::mkdtemp( t.data() ) == nullptr ) {
      throw serve_error( error::kind::io, "cannot create a temporary directory for uploads" );
   }
   m->temp = t;
   const unsigned threads = std::max( 1u, options.threads );
   m->http.new_task_queue = [ threads ] { return new httplib::ThreadPool( threads ); };
   // Answers go out in two writes (headers, body): without TCP_NODELAY the second waits
   // for the client's delayed ACK, 40 ms on Linux (measured: every answer of 1-30 KB took 44 ms).
   m->http.set_tcp_nodelay( true );
   m->http.set_read_timeout( 5 );
   m->http.set_write_timeout( 10 );
   m->http.set_keep_alive_timeout( 5 );
   m->http.set_keep_alive_max_count( 100 );
   m->http.set_payload_max_length( options.upload_limit + ( 1u << 20 ) );
   m->routes();
   m->port = options.port == 0 ? m->http.bind_to_any_port( options.host ) : ( m->http.bind_to_port( options.host, options.port ) ? options.port : -1 );
   if( m->port <= 0 ) {
      std::filesystem::remove_all( m->temp, ec );
      throw serve_error( error::kind::io, "cannot listen on " + options.host + ":" + std::to_string( options.port ) + ": " + std::strerror( errno ) );
   }
   m->janitor = std::thread( [ this ] {
      std::unique_lock< std::mutex > lock( m->janitor_mutex );
      const auto period = std::chrono::seconds( std::clamp( m->options.idle_timeout_s / 4, 1u, 30u ) );
      while( !m->stopping ) {
         m->janitor_wake.wait_for( lock, period );
         lock.unlock();
         m->remove_idle();
         lock.lock();
      }
   } );
}

server::~server()
{
   stop();
   {
      std::lock_guard< std::mutex > lock( m->janitor_mutex );
      m->stopping = true;
   }
   m->janitor_wake.notify_all();
   if( m->janitor.joinable() ) {
      m->janitor.join();
   }
   std::error_code ec;
   std::filesystem::remove_all( m->temp, ec );
}

int server::port() const
{
   return m->port;
}

std::string server::url() const
{
   const std::string host = m->options.host.find( ':' ) != std::string::npos ? "[" + m->options.host + "]" : m->options.host;
   return "http://" + host + ":" + std::to_string( m->port ) + "/";
}

void server::run()
{
   m->http.listen_after_bind();
}

void server::stop()
{
   m->http.stop();
}

}  // namespace benchlog::serve
