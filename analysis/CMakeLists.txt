# What a database says: the HTML report and its database reader (report), and the statistical
# comparison of a baseline and a candidate (compare).
foreach(part IN ITEMS report compare)
  add_subdirectory(${part})
endforeach()
