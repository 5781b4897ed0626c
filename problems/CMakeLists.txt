# problems: benchmark functions. Each knows only framework/.
add_library(starling_problems
  src/functions.cpp
  src/shift_rotation.cpp
  src/benchmark.cpp
  src/register.cpp
)
add_library(starling::problems ALIAS starling_problems)
target_include_directories(starling_problems PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(starling_problems PUBLIC starling::framework PRIVATE starling_warnings)
set_target_properties(starling_problems PROPERTIES EXPORT_NAME problems)
