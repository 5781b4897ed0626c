# The test suite: Catch2 (Debian's v2) through ctest. Each folder mirrors a layer and owns its
# CMakeLists.txt; starling_add_test() is the one way to declare a test program.
find_package(Catch2 2 REQUIRED)
include(Catch)

# Tests read the shared data (paper's DEM, reference vectors) from here.
get_filename_component(_default_shared "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)
set(STARLING_SHARED_DIR "${_default_shared}" CACHE PATH "the shared data folder")

add_library(starling_catch_main OBJECT support/catch_main.cpp)
target_link_libraries(starling_catch_main PUBLIC Catch2::Catch2)
# Catch2's runner is the slowest file of the build (110 s under the sanitizers at -O2 -g on a
# 2-core machine, 38 s at -O0) and nothing in it is worth optimising or debugging.
target_compile_options(starling_catch_main PRIVATE -O0 -g0)

# starling_add_test(NAME <name> SOURCES <files...> LIBRARIES <targets...>)
function(starling_add_test)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES} $<TARGET_OBJECTS:starling_catch_main>)
  target_link_libraries(${ARG_NAME} PRIVATE Catch2::Catch2 starling_warnings ${ARG_LIBRARIES})
  # The test programs' own files at -O1 in an optimised build and at -O0 in the sanitizer
  # build: the code under test is the libraries' (at -O3, or -O1 with the sanitizers), and the
  # tests' own files were a third of each build's compile time (-O0 halves it under the
  # sanitizers). x86-64 at -O0, -O1 and -O3 computes the same bits (no fused multiply-add in
  # the baseline, no reassociation without -ffast-math), so inline code in the headers agrees.
  target_compile_options(${ARG_NAME} PRIVATE $<$<CONFIG:Release>:-O1>
                                             $<$<CONFIG:RelWithDebInfo>:-O0>)
  target_include_directories(${ARG_NAME} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support
                                                 ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${ARG_NAME} PRIVATE
    STARLING_SHARED_DIR="${STARLING_SHARED_DIR}"
    STARLING_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STARLING_BINARY_DIR="${PROJECT_BINARY_DIR}"
    STARLING_EXECUTABLE="$<TARGET_FILE:starling>")
  catch_discover_tests(${ARG_NAME} TEST_PREFIX "${ARG_NAME}: " PROPERTIES ENVIRONMENT
                       "STARLING_SHARED_DIR=${STARLING_SHARED_DIR}")
endfunction()

file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS test_dirs)
  get_filename_component(area ${dir} NAME)
  # The tests of a plugin that is not built (STARLING_DISABLED_PLUGINS) are not built either.
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT area IN_LIST STARLING_DISABLED_PLUGINS)
    add_subdirectory(${dir})
  endif()
endforeach()
