// Downloads of the report's plots: each figure's SVG as a file of its own and the CSV of
// the data it draws, as data: URIs on <a download> links, so the page stays one file with
// no script and nothing outside itself.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace benchlog::report::detail {

// The page's rules for the charts' classes; a standalone SVG carries them too.
extern const char* const svg_style;

// One CSV field (spec/csv.md): quoted when it holds , " CR or LF, its " doubled; a text that
// starts with = + - @ TAB or CR and is not a number gets a leading ' (spreadsheet formula
// injection, as benchlog serve's CSV).
std::string csv_cell( std::string_view text );
// A number of a CSV: the shortest text that parses back to the same double (spec/csv.md);
// NaN, inf and -inf as `NaN`, `inf`, `-inf`.
std::string csv_number( double value );
// The fields as one CSV line, ended by LF (spec/csv.md).
std::string csv_row( const std::vector< std::string >& cells );

// The chart's <svg> as a file of its own: an XML declaration, its font (with fallbacks) as
// presentation attributes, the page's rules for its classes in a <style>, and a <title>;
// attribute values in ' (shorter as a data: URI).
std::string standalone_svg( std::string_view svg, std::string_view title );

// Several <svg> charts one below the other in one <svg> (a progress chart and its counts).
std::string stack_svgs( const std::vector< std::string >& svgs );

// data:MEDIA_TYPE,CONTENT with every byte outside RFC 3986's unreserved characters and
// ! $ ' ( ) * + , ; = : @ / ? percent-encoded: no & < > " # % or space is left, so the URI
// is a valid URL and goes into a "-quoted HTML attribute as it is, whatever the content.
std::string data_uri( std::string_view media_type, std::string_view content );

// Database text as part of a file name: letters, digits, '.', '_' and '-' kept, every run
// of other bytes one '_', at most 60 characters, never empty or starting with '.'.
std::string file_name_part( std::string_view text );

// The two links of a figure: `<experiment>-<attribute>-<plot>.svg` and `.csv`.
std::string download_links( const std::string& experiment, const std::string& attribute, const std::string& plot, const std::string& title, const std::string& svg, const std::string& csv );

}  // namespace benchlog::report::detail
