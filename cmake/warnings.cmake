# benchlog_warnings: the project's own warning flags, linked privately by every target.
add_library(benchlog_warnings INTERFACE)
target_compile_options(benchlog_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(BENCHLOG_WERROR)
  target_compile_options(benchlog_warnings INTERFACE -Werror)
endif()

if(BENCHLOG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # GCC's manual: sanitizers raise the rate of false -Wmaybe-uninitialized warnings
  # (GCC 12 reports them inside <regex> and <functional>), which -Werror would make fatal.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(benchlog_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()
