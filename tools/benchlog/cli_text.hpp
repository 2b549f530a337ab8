// Words that `benchlog` and `benchlog-produce` print alike: "did you mean",
// CLI11's range errors said in words, plurals, text wrapped to the terminal.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace CLI {
class App;
class ParseError;
}  // namespace CLI

namespace benchlog::cli {

// The candidate closest to `word` by edit distance (insertions, deletions,
// substitutions and swaps of two neighbours: `valdiate`, `--fromat`), if it is
// close enough to be a typo (at most a third of its length); empty otherwise.
std::string closest( std::string_view word, const std::vector< std::string >& candidates );

// The message of a CLI11 parse error in words: "--jobs: must be at least 1 (not 0)"
// instead of "Value 0 not in range 1 to 18446744073709551615", and for an unknown
// option "unknown option '--fromat'; did you mean '--format'?" (options of `app`).
std::string parse_error_message( const CLI::App& app, const CLI::ParseError& e );

// "1 run", "2 runs", "0 runs": `plural` is the word with its plural ending.
std::string count( std::size_t n, std::string_view singular, std::string_view plural );

// The terminal's width: $COLUMNS when it is a number from 20 to 1000, else 100.
std::size_t terminal_width();

// `items` joined with ", " after `head`, broken into lines of at most `width`
// columns; continuation lines start with `indent` spaces. Every line ends with '\n'.
std::string wrapped( std::string_view head, const std::vector< std::string >& items, std::size_t width, std::size_t indent );

// `text` after `head`, broken between words into lines of at most `width` columns
// (a word longer than a line stays whole); continuation lines start with `indent` spaces.
std::string wrapped_words( std::string_view head, std::string_view text, std::size_t width, std::size_t indent );

}  // namespace benchlog::cli
