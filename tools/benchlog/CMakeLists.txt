# The `benchlog` command line. Subcommands are the files in commands/: each
# registers itself, so the object library keeps them all (a static library would
# let the linker drop them).
file(GLOB benchlog_command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
# serve is a program of its own, benchlog-serve (below); `benchlog serve` runs it (serve_program.cpp).
list(REMOVE_ITEM benchlog_command_sources ${CMAKE_CURRENT_SOURCE_DIR}/commands/serve.cpp)
# What benchlog-produce shares with benchlog: temporary files removed on SIGINT
# (output.cpp) and the words of errors (cli_text.cpp).
add_library(benchlog_cli_base STATIC output.cpp cli_text.cpp)
target_include_directories(benchlog_cli_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(benchlog_cli_base PUBLIC benchlog::format CLI11::CLI11 PRIVATE benchlog_warnings)
add_library(benchlog_cli OBJECT command.cpp progress_bar.cpp ${benchlog_command_sources})
target_include_directories(benchlog_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# CLI11 is header-only: each file that includes it compiled all of its inline code
# again (20-30 s a file under the sanitizers). Two unity batches, one per core,
# compile it twice.
set_target_properties(benchlog_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
target_compile_definitions(benchlog_cli PRIVATE BENCHLOG_VERSION="${PROJECT_VERSION}")
target_link_libraries(benchlog_cli PUBLIC benchlog_cli_base benchlog::format CLI11::CLI11 nlohmann_json::nlohmann_json SQLite::SQLite3 Threads::Threads
  PRIVATE benchlog_warnings)
# Libraries of formats/, database/ and analysis/ that exist are linked in; a command uses only what it needs.
set(benchlog_cli_libraries benchlog::storage benchlog::sqlite benchlog::backends benchlog::postgres benchlog::json benchlog::csv benchlog::convert benchlog::migrate benchlog::report benchlog::compare)
foreach(lib IN LISTS benchlog_cli_libraries)
  if(TARGET ${lib})
    target_link_libraries(benchlog_cli PUBLIC ${lib})
  endif()
endforeach()

add_executable(benchlog main.cpp)
target_link_libraries(benchlog PRIVATE benchlog_cli benchlog_warnings)
# The C++ runtime linked in: loading and relocating libstdc++.so took about 2 ms
# of every run (50 page faults of a validation's 190), a tenth of validating a
# 20 MB log. And a position-dependent executable: as a PIE, its 6,000 relative
# relocations were applied and their pages copied at every start, another
# 0.9 ms (the shared libraries keep their address randomisation). Neither
# under the sanitizers, whose runtime replaces operator new.
if(NOT BENCHLOG_SANITIZE)
  target_link_options(benchlog PRIVATE -static-libstdc++ -static-libgcc -no-pie)
endif()
install(TARGETS benchlog EXPORT benchlog-targets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# benchlog-serve: the `serve` command with the server (serve/) linked in, run by `benchlog serve`
# from the folder of benchlog itself (commands/serve_program.cpp), so that no other command
# loads the server's 50 shared libraries (cpp-httplib, OpenSSL, librsvg, cairo, glib).
if(TARGET benchlog::serve)
  add_executable(benchlog-serve main.cpp command.cpp progress_bar.cpp commands/serve.cpp)
  target_compile_definitions(benchlog-serve PRIVATE BENCHLOG_VERSION="${PROJECT_VERSION}")
  target_link_libraries(benchlog-serve PRIVATE benchlog_cli_base benchlog::serve CLI11::CLI11 nlohmann_json::nlohmann_json SQLite::SQLite3 Threads::Threads benchlog_warnings)
  foreach(lib IN LISTS benchlog_cli_libraries)
    if(TARGET ${lib})
      target_link_libraries(benchlog-serve PRIVATE ${lib})
    endif()
  endforeach()
  target_compile_definitions(benchlog_cli PRIVATE BENCHLOG_SERVE_PROGRAM="benchlog-serve")
  add_dependencies(benchlog benchlog-serve)
  install(TARGETS benchlog-serve RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
