find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
ab_add_test(render_tests
  SOURCES
    attribute_blocks_test.cpp
    attribute_entries_test.cpp
    auto_range_test.cpp
    default_scene_test.cpp
    kernels_property_test.cpp
    ../geometry/test_surfaces.cpp
    exact_mode_test.cpp
    gl_cpu_test.cpp
    continuity_band_test.cpp
    watertight_render_test.cpp
    highlight_test.cpp
    patch_eval_test.cpp
    precision_test.cpp
    picking_test.cpp
    prepared_scene_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/geometry/test_surfaces.cpp
    render_fixtures.cpp
    shared_cases.cpp
    scene_test.cpp
    scene_writer_test.cpp
    value_cache_test.cpp
  LIBS ab_render ab_io ab_app OpenGL::OpenGL)
