// The SVG charts of benchlog serve, drawn with the report's SVG writer, scales,
// axes and palette (analysis/report/src), with the markers of docs/serve-api.md
// (class and data- attributes) that the page and the browser tests read. Every
// text from the database goes through svg_writer, which escapes it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "statistics.hpp"

namespace benchlog::serve::detail {

struct chart_frame {
   std::string kind;        // data-kind
   std::string attribute;   // data-attribute
   std::string planners;    // data-planners (comma list)
   double width = 628;      // logical pixels; text is 12 px
   double height = 393;
   bool log = false;        // log value axis
};

template< typename Item >
struct panel {
   std::string value;       // data-value ("" = the only panel)
   std::vector< Item > items;
};

struct box_item {
   std::string planner;
   std::size_t colour = 0;
   std::string variant;     // "" or "simplified" (before/after simplification)
   std::size_t runs = 0;
   report::detail::box_summary summary;
   std::vector< double > outliers;   // empty when hidden
};
std::string box_chart( const chart_frame& f, const std::vector< panel< box_item > >& panels, const std::string& y_label );

struct share_item {
   std::string planner;
   std::size_t colour = 0;
   std::size_t runs = 0, values = 0, trues = 0;
};
std::string share_chart( const chart_frame& f, const std::vector< panel< share_item > >& panels );

struct stack_item {
   std::string planner;
   std::size_t colour = 0;
   std::vector< std::size_t > counts;   // per category
};
struct category {
   std::string label;    // in the legend: "Exact solution (6)"
   std::string colour;
   std::string name;     // data-label: the enums table's description ("Exact solution")
   std::string value;    // data-value: the stored value ("" = no value)
};
std::string stack_chart( const chart_frame& f, const std::vector< panel< stack_item > >& panels, const std::vector< category >& categories );

struct cdf_item {
   std::string planner;
   std::size_t colour = 0;
   std::vector< double > sorted;   // usable values, ascending
   std::size_t total = 0;          // runs (the curve ends at sorted.size() / total)
};
std::string cdf_chart( const chart_frame& f, const std::vector< panel< cdf_item > >& panels, const std::string& x_label );

struct progress_item {
   std::string planner;
   std::size_t colour = 0;
   std::vector< double > time;                 // bin centres
   std::vector< double > mean, low, high;      // NaN: no data in the bin
   std::vector< std::size_t > measurements;    // per bin
   std::vector< double > point_time, point_value;   // individual measurements (a sample)
};
std::string progress_chart( const chart_frame& f, const std::vector< panel< progress_item > >& panels, const std::string& y_label, double bin_width, double opacity );

struct regression_item {
   std::string planner;
   std::size_t colour = 0;
   std::string version;
   report::detail::mean_interval value;
};
std::string regression_chart( const chart_frame& f, const std::vector< panel< regression_item > >& panels, const std::vector< std::string >& versions, const std::string& y_label, bool percent );

// A chart with only a message (no data for the selection).
std::string empty_chart( const chart_frame& f, const std::string& message );

}  // namespace benchlog::serve::detail
