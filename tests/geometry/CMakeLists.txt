ab_add_test(geometry_tests
  SOURCES
    attributes_test.cpp
    closest_point_test.cpp
    continuity_test.cpp
    nurbs_batch_test.cpp
    nurbs_edit_test.cpp
    nurbs_surface_test.cpp
    occt_peer.cpp
    parallel_for_test.cpp
    reference_distance_test.cpp
    reparam_nurbs_surface_test.cpp
    sample_field_test.cpp
    subdiv_surface_test.cpp
    tessellation_test.cpp
    test_surfaces.cpp
  LIBS ab_geometry ab_occt)
