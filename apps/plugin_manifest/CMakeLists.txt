# starling-plugin-manifest: the manifest of a plugin library (framework/.../plugin_manifest.hpp).
add_executable(starling_plugin_manifest main.cpp)
target_link_libraries(starling_plugin_manifest PRIVATE starling::core starling_warnings)
set_target_properties(starling_plugin_manifest PROPERTIES
  OUTPUT_NAME starling-plugin-manifest
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
  INSTALL_RPATH "$ORIGIN/../lib")
