# One binary for geometry/, its sources in folders that mirror the rooms.
ab_add_test(geometry_tests
  SOURCES
    model/attribute_catalogue_test.cpp
    model/attributes_test.cpp
    nurbs/nurbs_batch_test.cpp
    nurbs/nurbs_edit_test.cpp
    nurbs/nurbs_surface_test.cpp
    nurbs/offset_surface_test.cpp
    nurbs/reparam_nurbs_surface_test.cpp
    subdiv/subdiv_batch_test.cpp
    subdiv/subdiv_patch_table_test.cpp
    subdiv/subdiv_surface_test.cpp
    subdiv/subdiv_test_meshes.cpp
    tessellation/tessellation_test.cpp
    analysis/chordal_error_test.cpp
    analysis/closest_point_test.cpp
    analysis/continuity_test.cpp
    fields/reference_distance_test.cpp
    fields/sample_field_test.cpp
    occt_peer.cpp
    test_surfaces.cpp
  LIBS ab_geometry ab_occt)
