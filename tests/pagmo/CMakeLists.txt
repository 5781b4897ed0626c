# The pagmo bridge: pagmo algorithms as starling optimizers, starling problems as pagmo UDPs,
# pagmo's CEC suites as starling problems. Sizes are small: the whole file runs in seconds, also
# under the sanitizers.
starling_add_test(NAME pagmo_tests
  SOURCES problem_adapter_test.cpp optimizer_test.cpp infeasible_test.cpp cec_problem_test.cpp
  LIBRARIES starling::pagmo starling::algorithms starling::framework)

# The `native` preset's flags against Debian's libpagmo, without building the preset (a small
# program compiled with them; isa_guard.hpp's verdicts). Once, not again under the sanitizers.
if(NOT STARLING_SANITIZE AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  add_test(NAME "pagmo: the native preset's flags work with Debian's libpagmo"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/native/check_native_flags.sh
                   ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/native-check)
  set_tests_properties("pagmo: the native preset's flags work with Debian's libpagmo"
                       PROPERTIES TIMEOUT 300)
endif()
