// What a request asks for (the page's STATE, docs/serve-api.md) resolved against
// the catalog, and the plots, tables and downloads made from it.
#pragma once

#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "downloads.hpp"
#include "store.hpp"

namespace benchlog::serve::detail {

// A state value that names nothing in the database: HTTP 400, the message lists what exists.
class bad_request : public std::runtime_error {
public:
   explicit bad_request( const std::string& message ) : std::runtime_error( message ) {}
};

using parameters = std::map< std::string, std::string >;

struct selection {
   const problem* prob = nullptr;
   std::vector< std::size_t > experiments;      // of the problem, after version and e.* filters
   std::vector< bool > planner_selected;        // by catalog::planners index
   std::vector< std::size_t > planners;         // selected, in catalog order
   std::vector< bool > config_selected;         // by catalog::configs index (p.* filters)
   // "all (separate)": the parameters drawn apart, and each run's panel.
   std::vector< std::string > separate;         // "e.num_obstacles", "p.range"
   std::vector< std::string > groups;           // panel labels ("" = one panel)
   std::map< std::size_t, std::string > experiment_group;   // experiment -> its part of the label
   std::vector< std::string > config_group;     // by configs index
   std::string attribute;
   std::string version;                         // "" = every version (regression)
};

// Resolves the state; `all_versions` for regression (versions= instead of version=).
selection select( const catalog& c, const parameters& p, bool all_versions );
// The panel of a run (index into selection::groups), or -1 when filtered out.
int group_of( const selection& s, std::size_t experiment, std::uint32_t config );

struct document {
   std::string content_type;
   std::string body;
   std::string filename;   // for Content-Disposition
};

// One plot or table: kind in performance, cdf, simplification, progress, regression,
// missing, summary, compare; format in svg, pdf, png, csv, html, json.
document render( store& db, const parameters& p, const std::string& kind, const std::string& format );

// A CSV cell: quoted when needed; a cell that a spreadsheet would read as a formula
// (starting with = + - @, tab or carriage return, and not a number) gets a leading '.
// One home with the report's downloads (analysis/report/src/downloads.hpp).
using report::detail::csv_cell;

// SVG to PDF (vector, fonts embedded) or PNG with librsvg and cairo: the page is
// width_pt x height_pt points (PDF) or pixels (PNG).
std::string svg_to_pdf( const std::string& svg, double width_pt, double height_pt );
std::string svg_to_png( const std::string& svg, double width_px, double height_px );

}  // namespace benchlog::serve::detail
