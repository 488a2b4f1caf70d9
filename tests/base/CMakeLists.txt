ab_add_test(base_tests
  SOURCES
    check_test.cpp
    parallel_for_test.cpp
    progress_test.cpp
  LIBS ab_base)
