# CLI tests run the real executable and check stdout, stderr and the exit status.
ab_add_test(app_tests
  SOURCES
    bad_input_cli_test.cpp
    cad_cli_test.cpp
    cli_test.cpp
    continuity_cli_test.cpp
    edit_cli_test.cpp
    entries_cli_test.cpp
    export_cli_test.cpp
    fields_cli_test.cpp
    new_user_cli_test.cpp
    pick_cli_test.cpp
    progress_cli_test.cpp
    view_cli_test.cpp
    render_cli_test.cpp
    run_cli.cpp
    samples_cli_test.cpp
    subdiv_limits_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json glm::glm ab_stb)
target_compile_definitions(app_tests PRIVATE AB_EXECUTABLE="$<TARGET_FILE:attrblocks>"
                                            $<$<BOOL:${AB_SANITIZE}>:AB_SANITIZED>)
add_dependencies(app_tests attrblocks)

# The viewer's panels, laid out by ImGui on the CPU (no window).
ab_add_test(viewer_panel_tests SOURCES viewer_panels_test.cpp LIBS ab_app)

# The README's demo command: status 0, each example PNG listed once and written.
add_test(NAME demo.lists_each_example_png_once
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demo_output_check.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(demo.lists_each_example_png_once PROPERTIES TIMEOUT 300)

# Pieces of ab_app without the executable: the progress line (app/progress_line.h) on a pipe standing for the
# terminal, pickPixels against the whole preparation, the huge-page tunable's decision.
ab_add_test(app_unit_tests SOURCES huge_pages_test.cpp model_info_test.cpp pick_record_test.cpp progress_line_test.cpp LIBS ab_app)
