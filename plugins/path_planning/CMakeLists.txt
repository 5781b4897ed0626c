# path_planning: UAV path planning on real terrain (the paper's problem). A plugin in the full
# sense, registered through the registry like a third party's. Nothing in framework/ knows it.
#   starling_path_planning           (shared) terrain, scenario, cost model and its terms, the
#                                    uav-path problem: what a cost-term plugin links against;
#                                    GDAL, no libkml
#   starling_path_planning_mission   mission export (libkml for the Google Earth file)
#   starling_path_planning_commands  `plan`, `evaluate` and the registration: the plugin
find_package(GDAL REQUIRED)
find_package(LibKML REQUIRED)  # Debian's libkml-dev: writing the Google Earth mission file

add_library(starling_path_planning SHARED
  src/terrain/georeference.cpp
  src/terrain/geographic_frame.cpp
  src/terrain/terrain.cpp
  src/terrain/dem_loader.cpp
  src/terrain/builtin_terrain.cpp
  src/terrain/terrain_cache.cpp
  src/scenario/scenario.cpp
  src/scenario/path_model.cpp
  src/cost/path_geometry.cpp
  src/cost/path_cost_term.cpp
  src/cost/terms/length_term.cpp
  src/cost/terms/threat_term.cpp
  src/cost/terms/altitude_term.cpp
  src/cost/terms/smoothness_term.cpp
  src/cost/terms/no_fly_zones_term.cpp
  src/cost/reference_cost.cpp
  src/cost/safe_cost.cpp
  src/problem/uav_path_problem.cpp
  src/problem/path_operators.cpp
)
add_library(starling::path_planning ALIAS starling_path_planning)
target_include_directories(starling_path_planning PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(starling_path_planning
  PUBLIC starling::framework
  PRIVATE GDAL::GDAL starling_warnings)
target_include_directories(starling_path_planning PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(starling_path_planning PROPERTIES
  EXPORT_NAME path_planning
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

add_library(starling_path_planning_mission STATIC
  src/mission/mission.cpp
  src/mission/mission_files/mission_files.cpp
  src/mission/mission_files/waypoints_file.cpp
  src/mission/mission_files/qgc_plan_file.cpp
  src/mission/mission_files/kml_file.cpp
  src/mission/mission_files/geojson_file.cpp
  src/mission/mission_files/csv_file.cpp
)
target_link_libraries(starling_path_planning_mission
  PUBLIC starling_path_planning
  PRIVATE GDAL::GDAL kmldom kmlengine kmlbase starling_warnings)
# libkml's headers include each other as <kml/...> and are not warning-clean.
target_include_directories(starling_path_planning_mission SYSTEM PRIVATE ${LIBKML_INCLUDE_DIRS}/..)
if(STARLING_SANITIZE)
  # UBSan's vptr check needs the typeinfo of libkml's DOM classes, which Debian's libkml does
  # not export: the one file that uses them is built without that check (the rest of UBSan and
  # ASan still apply).
  set_source_files_properties(src/mission/mission_files/kml_file.cpp
                              PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()

add_library(starling_path_planning_commands STATIC
  src/commands/genotype_table.cpp
  src/commands/command_plan.cpp
  src/commands/command_evaluate.cpp
  src/register.cpp
)
target_link_libraries(starling_path_planning_commands
  PUBLIC starling_path_planning_mission
  PRIVATE Boost::program_options starling_warnings)
target_include_directories(starling_path_planning_commands PRIVATE
                           ${CMAKE_CURRENT_SOURCE_DIR}/src)

starling_builtin_plugin(TARGET starling_path_planning_commands
                        REGISTER starling::path_planning::register_components)
# The plugin file is lib/starling/plugins/libstarling_path_planning_plugin.so; the library it
# loads, lib/libstarling_path_planning.so, is also what a cost-term plugin links.
set_target_properties(starling_path_planning_commands_plugin PROPERTIES
                      OUTPUT_NAME starling_path_planning_plugin)
