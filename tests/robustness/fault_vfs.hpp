// A shim SQLite VFS for fault injection (test only): it wraps the default VFS and
// makes the k-th xWrite, xSync, xTruncate, xRead or xDelete fail, or tears the write
// that crosses a byte budget (a disk filling up). Registered as the default VFS, it
// sits under every connection of the process, benchlog's own included, so the
// merge and migrate code paths run unchanged. Every file goes through it: database,
// rollback journal, WAL and its index, temporary files.
#pragma once

#include <cstdint>
#include <string>

namespace benchlog::test {

enum class fault_op { write, sync, truncate, read, remove };
inline constexpr int fault_op_count = 5;

const char* to_string( fault_op op ) noexcept;

struct fault_plan {
   fault_op op = fault_op::write;
   std::uint64_t nth = 0;   // the nth call of op (1-based, all files together) fails; 0: none
   bool sticky = true;      // every later call of op fails too (a full disk stays full, a dead disk dead)
   // The result code: 0 for the op's own I/O error (SQLITE_IOERR_WRITE, _FSYNC,
   // _TRUNCATE, _READ, _DELETE). SQLITE_FULL on a write writes half of the bytes
   // first (a torn write); SQLITE_IOERR_SHORT_READ on a read zero-fills the buffer.
   int code = 0;
   // Bytes xWrite may write in all (UINT64_MAX: no limit): the write that crosses
   // the budget writes up to it and returns SQLITE_FULL, and so do all later writes.
   std::uint64_t write_budget = UINT64_MAX;
};

struct fault_counts {
   std::uint64_t calls[ fault_op_count ] = {};   // by fault_op, since the last arm()
   std::uint64_t bytes_written = 0;
   std::uint64_t injected = 0;                   // calls that failed on purpose
   std::uint64_t operator[]( fault_op op ) const noexcept { return calls[ int( op ) ]; }
};

// Registers the shim as the default VFS (once; later calls do nothing). Until
// arm(), it only counts.
void install_fault_vfs();
// Resets the counts and starts failing as planned.
void arm_faults( const fault_plan& plan );
// No more faults (the counts stay readable).
void disarm_faults();
fault_counts current_fault_counts();

// "write:12:0:1" = op, nth, code, sticky (the form of BENCHLOG_FAULT for the
// preloaded library, fault_preload.cpp); "budget:4096" = write budget. False when malformed.
bool parse_fault_plan( const std::string& text, fault_plan& plan );
std::string format_fault_plan( const fault_plan& plan );

}  // namespace benchlog::test
