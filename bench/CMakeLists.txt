# Google Benchmark programs (Debian's libbenchmark-dev). Speed targets live here, never in tests.
# Each folder owns its CMakeLists.txt and declares programs with starling_add_benchmark().
find_package(benchmark REQUIRED)

# starling_add_benchmark(NAME <name> SOURCES <files...> LIBRARIES <targets...>)
function(starling_add_benchmark)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE benchmark::benchmark starling_warnings ${ARG_LIBRARIES})
  target_include_directories(${ARG_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/bench)
  target_compile_definitions(${ARG_NAME} PRIVATE
    STARLING_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STARLING_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  set_target_properties(${ARG_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endfunction()

file(GLOB bench_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS bench_dirs)
  get_filename_component(area ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT area IN_LIST STARLING_DISABLED_PLUGINS)
    add_subdirectory(${dir})
  endif()
endforeach()
