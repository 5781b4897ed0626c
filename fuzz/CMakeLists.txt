# Fuzzing harnesses (docs/reliability.md). Each harness is one LLVMFuzzerTestOneInput in
# harnesses/. With STARLING_FUZZ (the `fuzz` preset: clang-14, libFuzzer, ASan + UBSan) each
# becomes a fuzzer, fuzz_<name>, run by tools/fuzz.sh. In the normal build each is linked with
# replay_main.cpp instead, and ctest replays its seed corpus and its regression inputs.
find_package(GDAL REQUIRED)
find_package(LibKML REQUIRED)

set(fuzz_harnesses experiment_reader scenario_reader dem_loader genotype_csv runs_jsonl
                   mission_writers)
set(fuzz_libraries_experiment_reader starling::framework starling::algorithms
                                     starling::problems starling_path_planning_commands)
set(fuzz_libraries_scenario_reader starling::path_planning)
set(fuzz_libraries_dem_loader starling::path_planning GDAL::GDAL)
set(fuzz_libraries_genotype_csv starling_path_planning_commands)
set(fuzz_libraries_runs_jsonl starling::framework)
set(fuzz_libraries_mission_writers starling_path_planning_mission kmldom kmlbase)

if(STARLING_FUZZ)
  add_custom_target(fuzz_all)
endif()
foreach(name IN LISTS fuzz_harnesses)
  if(STARLING_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} harnesses/${name}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_all ${target})
  else()
    set(target fuzz_replay_${name})
    add_executable(${target} harnesses/${name}.cpp replay_main.cpp)
  endif()
  target_link_libraries(${target} PRIVATE starling_warnings ${fuzz_libraries_${name}})
  target_include_directories(${target} SYSTEM PRIVATE ${LIBKML_INCLUDE_DIRS}/..)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  if(STARLING_SANITIZE AND name STREQUAL "mission_writers")
    # As for plugins/path_planning's kml_file.cpp: libkml exports no typeinfo for UBSan's vptr.
    target_compile_options(${target} PRIVATE -fno-sanitize=vptr)
  endif()
  if(NOT STARLING_FUZZ AND STARLING_BUILD_TESTS)
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    add_test(NAME "fuzz corpus: ${name}" COMMAND ${target} ${inputs})
    set_tests_properties("fuzz corpus: ${name}" PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
endforeach()
