// The page's files (serve/web/), compiled into the binary by serve/cmake/embed.cmake.
#pragma once

#include <cstddef>
#include <string>

namespace benchlog::serve::detail {

struct asset {
   const char* name;            // file name in serve/web ("index.html", "app.js")
   const unsigned char* data;
   std::size_t size;
};

// nullptr when there is no such file.
const asset* find_asset( const std::string& name );

}  // namespace benchlog::serve::detail
