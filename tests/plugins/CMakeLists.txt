# Plugin loading: test plugins built here, and an install + out-of-tree build of the template.
set(fixture_dir ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
starling_add_plugin(NAME test_walk SOURCES fixtures/walk_plugin.cpp
                    REGISTER test_plugin::register_components OUTPUT_DIRECTORY ${fixture_dir})
target_compile_definitions(test_walk PRIVATE ALGORITHM_NAME="test-walk")
starling_add_plugin(NAME test_walk_again SOURCES fixtures/walk_plugin.cpp
                    REGISTER test_plugin::register_components OUTPUT_DIRECTORY ${fixture_dir})
target_compile_definitions(test_walk_again PRIVATE ALGORITHM_NAME="test-walk")
# The walk plugin again, under another name and with a manifest: opened on first use.
starling_add_plugin(NAME test_lazy_walk SOURCES fixtures/walk_plugin.cpp MANIFEST
                    REGISTER test_plugin::register_components OUTPUT_DIRECTORY ${fixture_dir})
target_compile_definitions(test_lazy_walk PRIVATE ALGORITHM_NAME="test-lazy-walk")
add_library(test_wrong_abi MODULE fixtures/wrong_abi_plugin.cpp)
target_link_libraries(test_wrong_abi PRIVATE starling::framework)
add_library(test_no_entry MODULE fixtures/no_entry.cpp)
set_target_properties(test_wrong_abi test_no_entry PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${fixture_dir})
file(WRITE ${fixture_dir}/libnot_a_library.so "this is text, not an ELF file\n")

starling_add_test(NAME plugin_tests SOURCES plugin_loader_test.cpp plugin_manifest_test.cpp
                  LIBRARIES starling::framework)
target_compile_definitions(plugin_tests PRIVATE PLUGIN_FIXTURES="${fixture_dir}"
                           BUILTIN_PLUGINS="${CMAKE_BINARY_DIR}/lib/starling/plugins")
add_dependencies(plugin_tests test_walk test_walk_again test_lazy_walk test_wrong_abi
                 test_no_entry starling)

# Install into a temporary prefix, build the template and the Grey Wolf example out of tree
# against it, load them and run tiny experiments. Not under the sanitizers: the out-of-tree
# builds do not use the sanitizer runtime the installed libraries were built with.
if(NOT STARLING_SANITIZE)
  add_test(NAME "plugins: install, build out of tree, load, run"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_and_build_examples.sh
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install-test)
  set_tests_properties("plugins: install, build out of tree, load, run" PROPERTIES TIMEOUT 600)
endif()
