// Schema evolution in a merge: the columns the tables have, and the ones a log's
// experiment, planners and progress blocks add (spec/database.md, "Merging").
#pragma once

#include <map>
#include <string_view>
#include <vector>

#include "benchlog/storage.hpp"
#include "messages.hpp"

namespace benchlog::storage::detail {

// What the writer knows of the schema, read once per transaction: no other writer
// changes it while the write lock is held.
class schema_columns {
public:
   // Reads the columns of the experiments, runs and progress tables.
   void load( backend& db );

   // Adds the missing columns, setting `added` at once (a later one may fail).
   // Then notes, per column, whether an integer may be bound instead of its
   // canonical text: the same stored value for every type affinity but none (a
   // column without a type keeps text as text).
   void ensure( backend& db, table t, const std::vector< column_spec >& columns, std::vector< bool >& integer_ok, bool& added );

private:
   const column_info* find( table t, std::string_view name ) const;

   std::map< table, std::vector< column_info > > m_columns;
};

}  // namespace benchlog::storage::detail
