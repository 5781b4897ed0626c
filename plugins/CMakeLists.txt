# plugins: problems, encodings, algorithms and commands added through the registry, exactly as
# a third party would add them. Each declares itself with starling_builtin_plugin().
set(STARLING_DISABLED_PLUGINS "" CACHE STRING "plugin folders not to build (semicolon-separated)")
file(GLOB plugin_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS plugin_dirs)
  get_filename_component(plugin_name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT plugin_name IN_LIST STARLING_DISABLED_PLUGINS)
    add_subdirectory(${dir})
  endif()
endforeach()
