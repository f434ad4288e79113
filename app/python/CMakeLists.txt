# SPDX-License-Identifier: MIT
# The Python module `chute` (docs/PYTHON.md): a pybind11 extension `chute._chute` over the engine
# (gran::study -> gran::io -> gran::core; never Qt) plus the pure-Python package files beside it.
#
# The interpreter is chosen explicitly: a PATH may put another python3 first (pyenv, conda) that has no NumPy
# or a different ABI. Default: Debian's /usr/bin/python3 (where apt installs python3-numpy); choose another
# with -DPython_EXECUTABLE=/path/to/python3 (it needs its development headers, NumPy, and pytest for the tests).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built and tested for")
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
if(NOT Python_FOUND)
  message(FATAL_ERROR "GRAN_PYTHON=ON: no Python 3 interpreter with development headers found"
                      " (Python_EXECUTABLE='${Python_EXECUTABLE}'). Install python3-dev (scripts/install-deps.sh),"
                      " choose one with -DPython_EXECUTABLE=..., or configure with -DGRAN_PYTHON=OFF.")
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "GRAN_PYTHON=ON needs pybind11 (its CMake package, pybind11Config.cmake), which was not"
                      " found. Install it (Debian: pybind11-dev, in scripts/install-deps.sh), point"
                      " -Dpybind11_DIR=... at it, or configure with -DGRAN_PYTHON=OFF.")
endif()
# The module's arrays are NumPy arrays: fail now, not at the first import.
execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy" RESULT_VARIABLE _gran_numpy OUTPUT_QUIET ERROR_QUIET)
if(NOT _gran_numpy EQUAL 0)
  message(FATAL_ERROR "GRAN_PYTHON=ON: ${Python_EXECUTABLE} cannot import numpy. Install it (Debian: python3-numpy),"
                      " choose another interpreter with -DPython_EXECUTABLE=..., or configure with -DGRAN_PYTHON=OFF.")
endif()
message(STATUS "chute Python module for ${Python_EXECUTABLE} (Python ${Python_VERSION}, pybind11 ${pybind11_VERSION})")

# NO_EXTRAS: no link-time optimisation and no stripping; the engine libraries are linked as the CLI links
# them, so the module runs the CLI's machine code for the step (the bit-identity test relies on nothing else).
pybind11_add_module(chute_python NO_EXTRAS
  module.cpp
  py_convert.cpp
  py_simulation.cpp
  py_simulation_views.cpp
  py_study.cpp
  py_sweep.cpp)
target_link_libraries(chute_python PRIVATE gran::study gran_warnings)
# pybind11's headers are not -Wshadow clean; they are a system library here.

target_include_directories(chute_python SYSTEM PRIVATE ${pybind11_INCLUDE_DIRS})

# The package in the build tree: <build>/python/chute/{__init__.py,__init__.pyi,py.typed,_chute*.so}, so
# PYTHONPATH=<build>/python imports it without installing.
set(GRAN_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/chute)
set_target_properties(chute_python PROPERTIES OUTPUT_NAME _chute LIBRARY_OUTPUT_DIRECTORY ${GRAN_PYTHON_PACKAGE_DIR}
                                              AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
set(_gran_py_files chute/__init__.py chute/__init__.pyi chute/_files.py chute/py.typed)
foreach(f ${_gran_py_files})
  configure_file(${f} ${PROJECT_BINARY_DIR}/python/${f} COPYONLY)
endforeach()

# Installation: where the chosen interpreter looks for packages under CMAKE_INSTALL_PREFIX.
# Debian's python3 searches <prefix>/lib/python3.X/dist-packages for /usr/local and /usr (its posix_local and
# deb_system schemes); other interpreters use <prefix>/lib/python3.X/site-packages (posix_prefix).
# Override with -DGRAN_PYTHON_INSTALL_DIR=... (relative to the prefix, or absolute).
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
          "import sysconfig as s; v=s.get_python_version(); print(('lib/python%s/dist-packages' % v) if 'deb_system' in s.get_scheme_names() else s.get_path('platlib', 'posix_prefix', vars={'platbase': '', 'base': ''}).lstrip('/'))"
  OUTPUT_VARIABLE _gran_py_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(GRAN_PYTHON_INSTALL_DIR "${_gran_py_site}" CACHE STRING "Install folder of the chute package (relative to CMAKE_INSTALL_PREFIX)")
install(TARGETS chute_python LIBRARY DESTINATION ${GRAN_PYTHON_INSTALL_DIR}/chute COMPONENT python)
foreach(f ${_gran_py_files})
  install(FILES ${f} DESTINATION ${GRAN_PYTHON_INSTALL_DIR}/chute COMPONENT python)
endforeach()
