// The one exception type of benchlog's libraries. Each library's own exception
// (storage::database_error, sqlite::error, migrate::error, report::report_error, ...)
// derives from it, so that a front end maps what went wrong once: the command line
// to its exit code (tools/benchlog/command.cpp), Python to its exception classes
// (python/src/module.cpp), serve to an HTTP status (serve/src/server.cpp).
#pragma once

#include <stdexcept>
#include <string>

namespace benchlog {

class error : public std::runtime_error {
public:
   // What went wrong, in the three classes of spec/errors.md ("Exit codes").
   enum class kind {
      invalid,   // an input that was read but is not what was asked for (not a log, not a benchmark database)
      usage,     // the call itself: an option value refused, options that do not go together
      io,        // a file or database that cannot be read or written, a database failure
   };

   error( kind k, const std::string& message );
   ~error() override;
   error( const error& ) = default;
   error& operator=( const error& ) = default;

   [[nodiscard]] kind error_kind() const noexcept { return m_kind; }

private:
   kind m_kind;
};

}  // namespace benchlog
