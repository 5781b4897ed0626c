find_package(GDAL REQUIRED)
find_package(LibKML REQUIRED)
starling_add_test(NAME path_planning_tests
  SOURCES reference_parity_test.cpp safe_cost_test.cpp terrain_test.cpp scenario_test.cpp
          operators_test.cpp problem_test.cpp commands_test.cpp geographic_test.cpp
          mission_test.cpp dem_checks_test.cpp limits_test.cpp threat_grid_test.cpp
          cost_terms_test.cpp other_machine_test.cpp
  LIBRARIES starling_path_planning_commands starling::algorithms GDAL::GDAL kmldom kmlbase yaml-cpp)
# The command tests run the `starling` executable, which loads this plugin.
add_dependencies(path_planning_tests starling starling_path_planning_commands_plugin)
if(STARLING_SANITIZE)
  # As for plugins/path_planning's kml_file.cpp: libkml exports no typeinfo for UBSan's vptr check.
  set_source_files_properties(mission_test.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
