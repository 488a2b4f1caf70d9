ab_add_test(io_tests
  SOURCES
    obj_freeform_test.cpp
  LIBS ab_io)
