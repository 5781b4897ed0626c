starling_add_test(NAME framework_tests
  SOURCES random_test.cpp vector_math_test.cpp parameters_test.cpp encodings_test.cpp run_test.cpp constraints_test.cpp experiment_test.cpp
  LIBRARIES starling::framework yaml-cpp PkgConfig::SLEEF)
starling_add_test(NAME cli_tests SOURCES cli_test.cpp LIBRARIES starling::framework)
add_dependencies(cli_tests starling)
# The layers of docs/architecture.md: no include points upward.
add_test(NAME "framework: includes follow the layers"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
# The same bits on every machine: no code whose results feed a run calls glibc's varying libm.
add_test(NAME "framework: results use the portable math functions"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_portable_math.py ${PROJECT_SOURCE_DIR})
# The same bits with the AVX2 and AVX-512 versions of a loop: no fused multiply-add anywhere.
set(starling_machine_code
    $<TARGET_FILE:starling> $<TARGET_FILE:starling_core> $<TARGET_FILE:starling_experiment>
    $<TARGET_FILE:starling_analysis> $<TARGET_FILE:starling_path_planning>
    $<TARGET_FILE:starling_path_planning_commands_plugin>)
if(TARGET starling_pagmo_plugin)  # the bridge's own code; Debian's libpagmo is not ours
  list(APPEND starling_machine_code $<TARGET_FILE:starling_pagmo_plugin>)
endif()
add_test(NAME "framework: no fused multiply-add in starling's machine code"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_no_fused_multiply_add.sh
                 ${starling_machine_code})
