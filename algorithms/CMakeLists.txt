# algorithms: optimizers. Each knows only framework/.
add_library(starling_algorithms
  src/pso.cpp
  src/spso_plus.cpp
  src/qpso.cpp
  src/ga.cpp
  src/de.cpp
  src/abc.cpp
  src/cmaes.cpp
  src/lshade.cpp
  src/register.cpp
)
add_library(starling::algorithms ALIAS starling_algorithms)
target_include_directories(starling_algorithms PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(starling_algorithms PUBLIC starling::framework PRIVATE starling_warnings)
set_target_properties(starling_algorithms PROPERTIES EXPORT_NAME algorithms)
