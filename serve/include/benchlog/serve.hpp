// `benchlog serve`: Planner Arena's interactive viewer in one program (docs/serve-api.md).
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>

#include "benchlog/error.hpp"

namespace benchlog::serve {

struct server_options {
   std::string database;                  // an SQLite file or a postgresql:// URI
   std::string host = "127.0.0.1";
   int port = 8080;                       // 0: any free port (tests)
   std::uint64_t upload_limit = 100u << 20;   // bytes per upload request
   unsigned idle_timeout_s = 30 * 60;     // an upload is removed after this idle time
   // Worker threads: connections served at once. A connection holds its thread while
   // it sends its request (a slow client: up to 5 s per read), so more than the cores.
   unsigned threads = 32;
   bool quiet = false;                    // nothing but errors on err
   bool log_requests = false;             // one line per request on out
};

// Thrown when the database cannot be opened (kind io) or is not a benchmark database
// (kind invalid), or the port cannot be bound (io).
class serve_error : public benchlog::error {
public:
   using error::error;
};

class server {
public:
   // Opens the database (throws serve_error) and binds the port (throws serve_error).
   explicit server( const server_options& options, std::ostream& out, std::ostream& err );
   ~server();
   server( const server& ) = delete;
   server& operator=( const server& ) = delete;

   [[nodiscard]] int port() const;
   [[nodiscard]] std::string url() const;
   // Serves until stop() (from another thread or a signal handler's thread).
   void run();
   void stop();

   struct state;

private:
   std::unique_ptr< state > m;
};

// "100MB", "1.5GB", "4096" -> bytes; "30min", "90s", "2h" -> seconds. Throw std::invalid_argument.
std::uint64_t parse_size( const std::string& text );
unsigned parse_duration( const std::string& text );

}  // namespace benchlog::serve
