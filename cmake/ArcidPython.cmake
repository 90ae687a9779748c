# ARCID_PYTHON (AUTO/ON/OFF): the Python module needs Python 3 with its headers, numpy and
# pybind11. The Debian interpreter /usr/bin/python3 is preferred over any python3 earlier on
# PATH (a pyenv shim would build a module that the system Python cannot load); pass
# -DPython3_EXECUTABLE=... to choose another. Sets ARCID_PYTHON_ENABLED.
set(ARCID_PYTHON AUTO CACHE STRING "Build the Python module: AUTO (when its dependencies are found), ON, OFF")
set_property(CACHE ARCID_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(ARCID_PYTHON_ENABLED OFF)
if(NOT ARCID_PYTHON STREQUAL "OFF")
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the module")
  endif()
  if(ARCID_PYTHON STREQUAL "ON")
    set(required REQUIRED)
  endif()
  find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy ${required})
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG ${required})
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(ARCID_PYTHON_ENABLED ON)
  else()
    message(STATUS "arcid: Python 3 headers, numpy or pybind11 not found: no Python module")
  endif()
endif()

if(ARCID_PYTHON_ENABLED)
  # Where `cmake --install` puts the package: the interpreter's own package directory
  # (sysconfig platlib, e.g. /usr/local/lib/python3.11/dist-packages) relative to the install
  # prefix when it lies under it, so the default prefix installs straight into it and
  # `--prefix DIR` still installs under DIR (then DIR/lib/python3.X/... goes on PYTHONPATH).
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
    OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${platlib}" NORMALIZE under_prefix)
  if(under_prefix)
    file(RELATIVE_PATH default_dir "${CMAKE_INSTALL_PREFIX}" "${platlib}")
  else()
    cmake_path(GET platlib FILENAME leaf)
    set(default_dir "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${leaf}")
  endif()
  set(ARCID_PYTHON_INSTALL_DIR "${default_dir}" CACHE STRING
    "Install directory of the Python package arcid (relative: under the install prefix)")
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
    RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
  set(ARCID_PYTHON_TESTS ON)
  if(no_pytest)
    message(WARNING "arcid: pytest not importable by ${Python3_EXECUTABLE}: Python tests not registered")
    set(ARCID_PYTHON_TESTS OFF)
  endif()
  message(STATUS "arcid: Python module for ${Python3_EXECUTABLE}, installs into ${ARCID_PYTHON_INSTALL_DIR}")
endif()
