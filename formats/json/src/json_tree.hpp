// A JSON document as a tree that keeps the text of its numbers, for the reader of
// spec/json.md ("Reading"); nlohmann-json parses it, behind this header.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace benchlog::json::detail {

// A JSON value that keeps the text of its numbers: a double would lose
// "0.10000000000000001" or "1.50" and thereby the byte-exact round trip.
struct node {
   enum class kind : unsigned char { null, boolean, number, string, array, object };
   kind k = kind::null;
   bool b = false;
   std::string text;   // a string, or a number as written
   std::vector< node > items;
   std::vector< std::pair< std::string, node > > members;

   const node* find( std::string_view key ) const
   {
      for( const auto& [ name, value ] : members ) {
         if( name == key ) {
            return &value;
         }
      }
      return nullptr;
   }
};

// Parses `text` into `root`. On a syntax error, or a document nested too deep,
// returns false with the error's byte (nlohmann's: 1 past the offending byte, 0
// for too deep) and message.
bool parse_tree( std::string_view text, node& root, std::size_t& error_byte, std::string& error );

}  // namespace benchlog::json::detail
