# The `starling` executable: finds every component through the registry.
starling_write_builtin_plugins(${CMAKE_CURRENT_BINARY_DIR}/builtin_plugins.cpp)
get_property(builtin_plugin_targets GLOBAL PROPERTY STARLING_BUILTIN_PLUGIN_TARGETS)

add_executable(starling
  main.cpp
  builtin_components.cpp
  command_list.cpp
  command_run.cpp
  command_stats.cpp
  command_report.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_plugins.cpp
)
target_link_libraries(starling PRIVATE
  starling::framework starling::algorithms starling::problems
  ${builtin_plugin_targets}
  Boost::program_options starling_warnings)
target_include_directories(starling PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(starling PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
