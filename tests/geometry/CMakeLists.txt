ab_add_test(geometry_tests
  SOURCES
    attributes_test.cpp
    nurbs_surface_test.cpp
  LIBS ab_geometry ab_occt)
