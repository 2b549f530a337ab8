# The Python module (python/, issue 13). One interpreter builds, installs and tests
# it: Python3_EXECUTABLE. Its default is Debian's /usr/bin/python3 rather than the
# first python3 on PATH (a pyenv shim, conda or a venv may come first, and a module
# built for one interpreter does not import in another); pick another with
# -DPython3_EXECUTABLE=/path/to/python3.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the benchlog module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development QUIET)   # python3-dev
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)                             # pybind11-dev
endif()
# Under the sanitizers the extension would need the ASan runtime preloaded into the
# interpreter (LD_PRELOAD=libasan.so python3 ...), and CPython's own allocations
# then flood the leak checker: the sanitizer build leaves the module out.
cmake_dependent_option(BENCHLOG_PYTHON "Build the Python module (pybind11)" ON
  "Python3_FOUND;pybind11_FOUND;NOT BENCHLOG_SANITIZE" OFF)
if(BENCHLOG_PYTHON)
  # Where `cmake --install` puts the package, relative to the prefix, decided at
  # install time from the prefix: Debian's python3 imports /usr/lib/python3/dist-packages
  # (the .deb) and /usr/local/lib/python3.X/dist-packages; any other prefix gets
  # lib/python3/dist-packages (add it to PYTHONPATH). -DBENCHLOG_PYTHON_INSTALL_DIR= overrides.
  set(BENCHLOG_PYTHON_INSTALL_DIR "" CACHE STRING "Install directory of the benchlog Python package, relative to the prefix (empty: chosen from the prefix)")
  set(benchlog_python_version_dir "python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}")
endif()
