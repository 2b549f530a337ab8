# `cpack -G DEB` in the build directory: benchlog_<version>_<arch>.deb with the
# command-line tools (benchlog, benchlog-produce), the libraries, headers and CMake
# package, and the Python module, installed under /usr. Depends is what
# dpkg-shlibdeps finds for the programs and the module (dpkg-dev), plus the
# interpreter the module was built for.
# cpack (and `make install`) take the build as it is instead of building every target first
# (tests included): build, then package.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
set(CPACK_PACKAGE_NAME benchlog)
set(CPACK_PACKAGE_VENDOR benchlog)
set(CPACK_PACKAGE_CONTACT "benchlog maintainers <benchlog@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION "Validate, convert and merge the benchmark logs of OMPL and other motion\n planning libraries; write them from C++ or Python (import benchlog).")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Executables and the module without debug information (static libraries keep theirs).
set(CPACK_STRIP_FILES ON)
set(depends "")
if(BENCHLOG_PYTHON)
  # The module's ABI is that of one Python minor version.
  math(EXPR next_minor "${Python3_VERSION_MINOR} + 1")
  set(depends "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${next_minor})")
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-numpy, python3-pandas")
endif()
# find_package(benchlog) needs libsqlite3-dev for the database libraries only
# (cmake/benchlogConfig.cmake.in).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${depends}")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libsqlite3-dev, cmake")
include(CPack)
