# python: the `starling` Python module (pybind11), built against Debian's /usr/bin/python3 when
# pybind11 (pybind11-dev) and Python's headers (python3-dev) are found; skipped with a message
# otherwise. The build tree holds the package exactly as an install does:
#   <build>/lib/python3.X/dist-packages/starling/{__init__.py,_starling*.so,...}
# so the tests and the examples import it from there (PYTHONPATH), and `cmake --install` puts it
# into <prefix>/lib/python3.X/dist-packages (on Debian's sys.path for the prefix /usr/local).
# docs/python.md describes the module.
option(STARLING_BUILD_PYTHON "Build the Python module (needs pybind11-dev and python3-dev)" ON)
if(NOT STARLING_BUILD_PYTHON)
  return()
endif()
if(STARLING_SANITIZE)
  # An ASan-instrumented extension cannot be loaded into Debian's (uninstrumented) python3
  # without preloading the ASan runtime: the sanitizer build leaves the module out; the release
  # and ci builds build and test it.
  message(STATUS "starling Python module: not built under STARLING_SANITIZE")
  return()
endif()
set(STARLING_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
    "the Python the module is built for (Debian's, not a pyenv one on PATH)")
if(NOT EXISTS ${STARLING_PYTHON_EXECUTABLE})
  message(STATUS "starling Python module: not built (${STARLING_PYTHON_EXECUTABLE} not found)")
  return()
endif()
set(Python_EXECUTABLE ${STARLING_PYTHON_EXECUTABLE})
find_package(Python 3.9 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "starling Python module: not built (install python3-dev and pybind11-dev)")
  return()
endif()
message(STATUS "starling Python module: built for ${Python_EXECUTABLE} (${Python_VERSION}), "
               "pybind11 ${pybind11_VERSION}")

set(STARLING_PYTHON_INSTALL_DIR
    lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages CACHE STRING
    "where `cmake --install` puts the starling package, relative to the prefix")
set(package_build_dir ${PROJECT_BINARY_DIR}/${STARLING_PYTHON_INSTALL_DIR}/starling)
set_property(GLOBAL PROPERTY STARLING_PYTHON_PATH ${PROJECT_BINARY_DIR}/${STARLING_PYTHON_INSTALL_DIR})

pybind11_add_module(starling_python MODULE NO_EXTRAS
  src/module.cpp
  src/session.cpp
  src/json_to_python.cpp
  src/parameters_from_python.cpp
  src/python_problem.cpp
  src/result_to_python.cpp
)
target_link_libraries(starling_python PRIVATE
  starling::framework starling::algorithms starling::problems starling_warnings)
# From the installed package folder to the prefix's library folder (libstarling_core and the others).
# GNUInstallDirs is included here too: the top level includes it after this folder, and on a
# first configure CMAKE_INSTALL_LIBDIR would still be empty.
include(GNUInstallDirs)
file(RELATIVE_PATH package_to_lib /prefix/${STARLING_PYTHON_INSTALL_DIR}/starling
     /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(starling_python PROPERTIES
  OUTPUT_NAME _starling
  LIBRARY_OUTPUT_DIRECTORY ${package_build_dir}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  INSTALL_RPATH "$ORIGIN/${package_to_lib}")
get_property(builtin_plugin_targets GLOBAL PROPERTY STARLING_BUILTIN_PLUGIN_TARGETS)
if(builtin_plugin_targets)
  add_dependencies(starling_python ${builtin_plugin_targets})
endif()

# The pure-Python part, copied into the build tree's package (re-copied when it changes).
set(python_sources __init__.py)
foreach(file IN LISTS python_sources)
  configure_file(starling/${file} ${package_build_dir}/${file} COPYONLY)
endforeach()
# Where the built-in plugins are: the build tree's folder here, the prefix's once installed
# (relative to the package, so the prefix may be moved).
set(STARLING_PLUGIN_DIRECTORY_EXPRESSION "r'${PROJECT_BINARY_DIR}/lib/starling/plugins'")
configure_file(starling/_layout.py.in ${package_build_dir}/_layout.py @ONLY)
file(RELATIVE_PATH package_to_plugins /prefix/${STARLING_PYTHON_INSTALL_DIR}/starling
     /prefix/${CMAKE_INSTALL_LIBDIR}/starling/plugins)
set(STARLING_PLUGIN_DIRECTORY_EXPRESSION
    "os.path.join(os.path.dirname(os.path.abspath(__file__)), r'${package_to_plugins}')")
configure_file(starling/_layout.py.in ${CMAKE_CURRENT_BINARY_DIR}/install/_layout.py @ONLY)

install(TARGETS starling_python LIBRARY DESTINATION ${STARLING_PYTHON_INSTALL_DIR}/starling)
foreach(file IN LISTS python_sources)
  install(FILES starling/${file} DESTINATION ${STARLING_PYTHON_INSTALL_DIR}/starling)
endforeach()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/install/_layout.py
        DESTINATION ${STARLING_PYTHON_INSTALL_DIR}/starling)
