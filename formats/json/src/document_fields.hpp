// The fields of a benchlog JSON document (spec/json.md, "Reading"): each read as
// the schema says or refused with a shape_error that names it by JSON Pointer.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "benchlog/model.hpp"
#include "benchlog/value.hpp"
#include "json_tree.hpp"

namespace benchlog::json::detail {

// A document that does not follow the schema: where and what.
struct shape_error {
   std::string path;
   std::string message;
};

// Throws the shape_error at `path` ("/" for the root).
[[noreturn]] void fail( const std::string& path, const std::string& message );

// The JSON Pointer of a member or an item under `path`.
std::string child( const std::string& path, std::string_view key );
std::string child( const std::string& path, std::size_t index );

// `n` when it is a `k`.
const node& expect( const node& n, node::kind k, const std::string& path );
const node& member( const node& object, std::string_view key, const std::string& path );

// A text that becomes (part of) one log line: no line ends inside.
std::string line_string( const node& n, const std::string& path );
std::string line_member( const node& object, std::string_view key, const std::string& path );
std::optional< std::string > optional_line( const node& object, std::string_view key, const std::string& path );

std::size_t index_of( const node& n, const std::string& path );

// The cell text a JSON value stands for, without any "text" entry.
std::string value_text( const node& v, value_kind kind, const std::string& path );

// The cell: the recorded text when it still matches the value (an edited value wins).
std::string cell_text( const node& v, const node* text, value_kind kind, const std::string& path );

void check_cell( const std::string& cell, const std::string& path );
void check_progress_value( const std::string& cell, const std::string& path );

// A count line: as recorded in "layout", or "<size> <words>".
count_line count_of( const node* layout, std::string_view key, std::size_t size, std::string_view words, const std::string& path );

std::vector< property_decl > properties_of( const node& list, const std::string& path );
std::optional< multi_line_block > block_of( const node& object, std::string_view key, const std::string& path );

// A header value of one word (time limit, run count, ...), its text as recorded when it matches.
text_line typed_line( const node& root, const node* texts, std::string_view key, value_kind kind, const std::string& path );
std::optional< text_line > optional_typed_line( const node& root, const node* texts, std::string_view key, value_kind kind, const std::string& path );

}  // namespace benchlog::json::detail
