ab_add_test(io_tests
  SOURCES
    cad_model_codec_test.cpp
    cad_closest_point_test.cpp
    cad_continuity_test.cpp
    cad_reader_test.cpp
    watertight_test.cpp
    mesh_welding.cpp
    export_test.cpp
    isolated_call_test.cpp
    mesh_reader_test.cpp
    obj_freeform_test.cpp
    obj_writer_test.cpp
    obj_subdiv_tags_test.cpp
    sample_ply_test.cpp
    ../geometry/test_surfaces.cpp
  LIBS ab_io ab_occt OpenMeshCore opensubdiv_cpu)
