# Converters between logs, SQLite/PostgreSQL databases, JSON and CSV. Each
# subdirectory is one library; a missing one is simply not built yet.
foreach(part IN ITEMS storage sqlite postgres backends json csv migrate report compare)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
