starling_add_test(NAME problems_tests
  SOURCES functions_test.cpp shift_rotation_test.cpp registration_test.cpp
  LIBRARIES starling::problems)
# PSO and SPSO on the benchmark functions (the optimizer and encodings meet the problems here).
starling_add_test(NAME problems_pso_tests
  SOURCES pso_test.cpp
  LIBRARIES starling::problems starling::algorithms)
