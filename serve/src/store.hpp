// The data layer of benchlog serve: one benchmark database (an SQLite file opened
// read-only as untrusted input, or a live PostgreSQL database), its catalog (what
// the page builds its widgets from, read at once: experiments, planners, column
// names, enums) and columnar caches of run and progress values, each built on its
// first use by one scan and shared by every request after it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "benchlog/error.hpp"

namespace benchlog::serve::detail {

// A failure of the database (unreadable, not a benchmark database, a query over
// its limits); `invalid` when the content is at fault, not the machine.
class store_error : public benchlog::error {
public:
   store_error( const std::string& message, bool invalid ) : error( invalid ? kind::invalid : kind::io, message ) {}
   [[nodiscard]] bool invalid() const noexcept { return error_kind() == kind::invalid; }
};

enum class attribute_kind { numeric, boolean, enumeration, text, empty };
const char* kind_name( attribute_kind k );

struct experiment_row {
   std::int64_t id = 0;
   std::string name, version, hostname, cpuinfo, date;
   double timelimit = 0, memorylimit = 0;   // NaN when NULL
   std::int64_t runcount = 0;
   // Aligned with catalog::parameter_columns; nullopt = NULL.
   std::vector< std::optional< std::string > > parameters;
};

// Planners grouped by label (the name without geometric_/control_), as in Planner Arena.
struct planner_row {
   std::string label;
   std::vector< std::string > names;
   std::vector< std::int64_t > config_ids;
   // Per configuration: its settings ("key = value" lines of plannerConfigs.settings).
   std::vector< std::map< std::string, std::string > > settings;
};

struct attribute_info {
   std::string name;
   std::string declared_type;
   attribute_kind kind = attribute_kind::numeric;
   std::map< std::int64_t, std::string > labels;   // enums: value -> description
};

// Experiments of one name and the same time and memory limits: one problem of the
// page. Versions and parameter values are chosen inside it.
struct problem {
   std::string label;
   std::vector< std::size_t > experiments;   // indices into catalog::experiments
};

struct catalog {
   std::vector< std::string > parameter_columns;       // experiments columns after the 12 fixed ones
   std::vector< experiment_row > experiments;          // by id
   std::vector< planner_row > planners;                // by first appearance
   std::map< std::int64_t, std::size_t > config_planner;   // plannerConfigs.id -> planners index
   struct config_row {
      std::int64_t id = 0;
      std::size_t planner = 0;
      const std::map< std::string, std::string >* settings = nullptr;   // in planners[planner].settings
   };
   std::vector< config_row > configs;                   // plannerConfigs by id
   std::map< std::int64_t, std::size_t > config_index;  // plannerConfigs.id -> configs index
   std::vector< std::string > planner_parameters;      // every settings key, sorted
   std::vector< attribute_info > attributes;           // runs columns after id, experimentid, plannerid
   std::vector< std::string > progress_columns;        // progress columns after runid, time
   std::vector< problem > problems;
   std::vector< std::string > versions;                // digit-aware order

   [[nodiscard]] const attribute_info* find_attribute( const std::string& name ) const;
   [[nodiscard]] const problem* find_problem( const std::string& label ) const;
};

// "1.10" after "1.9": runs of digits compare as numbers.
bool version_less( const std::string& a, const std::string& b );

// The runs of one experiment, in id order.
struct run_block {
   std::vector< std::int64_t > ids;
   std::vector< std::uint32_t > planner;   // catalog::planners index (runs of unknown planners are left out)
   std::vector< std::uint32_t > config;    // catalog::configs index
};

// One run attribute's values for every experiment, aligned with the run blocks; NaN = missing.
using run_column = std::vector< std::vector< double > >;

// Progress rows of one experiment for one progress column: run position in the block, time, value.
struct progress_rows {
   std::vector< std::uint32_t > run;
   std::vector< double > time;
   std::vector< double > value;
};

struct limits {
   std::uint64_t max_bytes = 0;          // database file size (page count x page size); 0 = none
   unsigned query_ms = 30000;            // one query's time limit
   std::size_t max_experiments = 100000;
   std::size_t max_columns = 2000;
};

class store {
public:
   // target: an SQLite path, or a postgresql:// / postgres:// URI. `untrusted`: an
   // upload, checked with PRAGMA quick_check before use. Throws store_error.
   store( const std::string& target, const limits& l, bool untrusted );
   ~store();
   store( const store& ) = delete;
   store& operator=( const store& ) = delete;

   [[nodiscard]] const std::string& target() const { return m_target; }
   [[nodiscard]] bool postgresql() const;
   [[nodiscard]] std::shared_ptr< const catalog > get_catalog();
   [[nodiscard]] std::shared_ptr< const std::vector< run_block > > runs();
   [[nodiscard]] std::shared_ptr< const run_column > column( const std::string& attribute );
   [[nodiscard]] std::shared_ptr< const progress_rows > progress( std::size_t experiment, const std::string& column );

   // PostgreSQL: when the data changed since the catalog was read (new max ids,
   // checked at most once a second), drops the catalog and every cache.
   void refresh();
   // A value computed once per key and kept with the caches (dropped with them when a
   // PostgreSQL database changes); `make` runs under a lock, one at a time.
   std::shared_ptr< const void > memo( const std::string& key, const std::function< std::shared_ptr< const void >() >& make );
   // Finished answers (a plot in one format for one state), kept with the caches up to
   // 32 MB in all (then dropped and collected again): nullptr when not kept.
   std::shared_ptr< const void > find_answer( const std::string& key );
   void keep_answer( const std::string& key, std::shared_ptr< const void > answer, std::size_t bytes );
   // Bytes held by the caches (for tests and the bench).
   [[nodiscard]] std::size_t cache_bytes();

   struct source;   // the connection (src/store.cpp)

private:
   struct caches;
   std::shared_ptr< caches > current();

   std::string m_target;
   std::unique_ptr< source > m_source;
   std::mutex m_db;        // one query at a time on the connection
   std::mutex m_memo;      // one memo computation at a time
   std::mutex m_state;     // guards m_caches
   std::shared_ptr< caches > m_caches;
   std::int64_t m_last_check_ms = 0;
   std::string m_fingerprint;
};

}  // namespace benchlog::serve::detail
