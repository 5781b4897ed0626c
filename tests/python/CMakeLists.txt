# The Python module's pytest suite (Debian's python3-pytest), one ctest test per file, run with
# the module the build made (the package folder of python/CMakeLists.txt on PYTHONPATH).
# run_pytest.py turns "pytest is not installed" into a skip (a failure under CI=true) and
# "no test collected" (pytest's exit status 5) into a failure.
if(NOT TARGET starling_python)
  return()
endif()
get_property(python_path GLOBAL PROPERTY STARLING_PYTHON_PATH)
set(python_tests
  test_list_and_plugins   # list(), plugins, version
  test_plan               # plan(): arrays, terms, trace; parity with `starling plan`
  test_evaluate           # evaluate(): parity with `starling evaluate`
  test_python_problem     # a Python problem under every optimizer and encoding, GIL, errors
  test_run_and_results    # run(), load_results(), DataFrame; parity with `starling run`
  test_errors             # exceptions carry the CLI's messages
  test_example            # examples/python/plan_and_plot.py
  test_installed          # `cmake --install`: the package imports from the prefix
)
foreach(module IN LISTS python_tests)
  add_test(NAME "python: ${module}"
           COMMAND ${STARLING_PYTHON_EXECUTABLE} -B ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/${module}.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("python: ${module}" PROPERTIES
    ENVIRONMENT "PYTHONPATH=${python_path};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;STARLING_EXECUTABLE_UNDER_TEST=$<TARGET_FILE:starling>;STARLING_SHARED_DIR=${STARLING_SHARED_DIR};STARLING_BINARY_DIR=${PROJECT_BINARY_DIR};STARLING_CMAKE=${CMAKE_COMMAND}"
    SKIP_RETURN_CODE 77
    LABELS python)
endforeach()
