// The parts of the module benchlog._benchlog, one file each; module.cpp calls them.
// Every call that parses, merges or converts releases the GIL
// (py::gil_scoped_release) and touches no Python object while it is released.
#pragma once

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/diagnostic.hpp"

namespace benchlog::python {

namespace py = pybind11;

void bind_read( py::module_& m );      // validate, read, Diagnostic, Report, the core of Log
void bind_writer( py::module_& m );    // LogWriter, Planner, Run, PlannerStatus
void bind_merge( py::module_& m );     // merge, MergeSummary, LogResult
void bind_convert( py::module_& m );   // convert

// A Python str from bytes of a log: invalid UTF-8 is kept as lone surrogates
// (errors="surrogateescape"), as Python does for file names.
py::str text( std::string_view s );

// The Diagnostic objects of `diagnostics`, with the texts of format_json_object()
// (so they equal `benchlog validate --format json`, invalid UTF-8 replaced).
py::list to_python( const std::vector< diagnostic >& diagnostics );

// "1 run", "2 runs": the counts of the reprs.
std::string plural( std::size_t n, const char* word );

// A path argument: str or os.PathLike.
std::string path_argument( const py::handle& path );

// A failed system call on a named file. module.cpp translates it into
// OSError(errno, strerror, filename), which Python makes the errno's subclass
// (FileNotFoundError, PermissionError, IsADirectoryError, ...), as open() does.
struct os_error : std::runtime_error {
   os_error( int error, std::string file );
   int error;
   std::string file;
};

// Writes `data` to `path` through a detail::atomic_file, so that `path` is never
// half-written (the CLI's atomic_output also installs signal handlers, which must
// stay Python's in an interpreter). Throws os_error.
void write_file_atomically( const std::string& path, std::string_view data );

}  // namespace benchlog::python
