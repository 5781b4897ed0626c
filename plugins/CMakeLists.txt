# plugins: problems, encodings, algorithms and commands added through the registry, exactly as
# a third party would add them. Each declares itself with starling_builtin_plugin().
file(GLOB plugin_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS plugin_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
