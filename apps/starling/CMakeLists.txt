# The `starling` executable: finds every component through the registry. Built-in plugins are
# not linked: the executable loads them at start-up from ../lib/starling/plugins, exactly as it
# loads a third party's.
get_property(builtin_plugin_targets GLOBAL PROPERTY STARLING_BUILTIN_PLUGIN_TARGETS)

add_executable(starling
  main.cpp
  builtin_components.cpp
  command_list.cpp
  command_run.cpp
  stop_signals.cpp
  command_stats.cpp
  command_report.cpp
  command_merge.cpp
)
target_link_libraries(starling PRIVATE
  starling::framework starling::algorithms starling::problems
  Boost::program_options starling_warnings)
target_include_directories(starling PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(starling PRIVATE STARLING_REPORT_SOURCE_DIR="${PROJECT_SOURCE_DIR}/tools/report")
set_target_properties(starling PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
                                          INSTALL_RPATH "$ORIGIN/../lib")
# Under mpirun, `starling run` spreads an experiment over the ranks (framework/mpi).
if(TARGET starling_mpi)
  target_sources(starling PRIVATE command_run_mpi.cpp)
  target_link_libraries(starling PRIVATE starling::mpi)
  target_compile_definitions(starling PRIVATE STARLING_HAVE_MPI=1)
endif()
if(builtin_plugin_targets)
  add_dependencies(starling ${builtin_plugin_targets})
endif()
