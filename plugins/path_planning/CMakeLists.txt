# path_planning: UAV path planning on real terrain (the paper's problem). A plugin in the full
# sense: its own library, registered through the registry like a third party's, with GDAL for
# the terrain. Nothing in framework/ knows it.
find_package(GDAL REQUIRED)
find_package(LibKML REQUIRED)  # Debian's libkml-dev: writing the Google Earth mission file

add_library(starling_path_planning
  src/georeference.cpp
  src/geographic_frame.cpp
  src/terrain.cpp
  src/dem_loader.cpp
  src/builtin_terrain.cpp
  src/terrain_cache.cpp
  src/scenario.cpp
  src/path_model.cpp
  src/reference_cost.cpp
  src/safe_cost.cpp
  src/uav_path_problem.cpp
  src/path_operators.cpp
  src/genotype_table.cpp
  src/mission.cpp
  src/mission_files/mission_files.cpp
  src/mission_files/waypoints_file.cpp
  src/mission_files/qgc_plan_file.cpp
  src/mission_files/kml_file.cpp
  src/mission_files/geojson_file.cpp
  src/mission_files/csv_file.cpp
  src/command_plan.cpp
  src/command_evaluate.cpp
  src/register.cpp
)
add_library(starling::path_planning ALIAS starling_path_planning)
target_include_directories(starling_path_planning PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(starling_path_planning
  PUBLIC starling::framework
  PRIVATE GDAL::GDAL kmldom kmlengine kmlbase Boost::program_options starling_warnings)
# libkml's headers include each other as <kml/...> and are not warning-clean.
target_include_directories(starling_path_planning SYSTEM PRIVATE ${LIBKML_INCLUDE_DIRS}/..)
if(STARLING_SANITIZE)
  # UBSan's vptr check needs the typeinfo of libkml's DOM classes, which Debian's libkml does
  # not export: the one file that uses them is built without that check (the rest of UBSan and
  # ASan still apply).
  set_source_files_properties(src/mission_files/kml_file.cpp
                              PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()

starling_builtin_plugin(TARGET starling_path_planning
                        REGISTER starling::path_planning::register_components)
