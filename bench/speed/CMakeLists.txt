# The speed figures of docs/performance.md as ratios measured side by side in one program.
set(speed_libraries starling::path_planning starling::algorithms starling::framework)
if(TARGET starling::pagmo)
  list(APPEND speed_libraries starling::pagmo)
endif()
starling_add_benchmark(NAME speed_ratios SOURCES speed_ratios.cpp LIBRARIES ${speed_libraries})
if(TARGET starling::pagmo)
  target_compile_definitions(speed_ratios PRIVATE STARLING_SPEED_WITH_PAGMO=1)
endif()
# The memory figures run this build's executable.
target_compile_definitions(speed_ratios PRIVATE STARLING_EXECUTABLE="$<TARGET_FILE:starling>")
add_dependencies(speed_ratios starling)
