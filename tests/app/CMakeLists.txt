# CLI tests run the real executable and check stdout, stderr and the exit status.
ab_add_test(app_tests
  SOURCES
    bad_input_cli_test.cpp
    cad_cli_test.cpp
    cli_test.cpp
    continuity_cli_test.cpp
    edit_cli_test.cpp
    export_cli_test.cpp
    fields_cli_test.cpp
    new_user_cli_test.cpp
    pick_cli_test.cpp
    view_cli_test.cpp
    render_cli_test.cpp
    run_cli.cpp
    samples_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json glm::glm ab_stb)
target_compile_definitions(app_tests PRIVATE AB_EXECUTABLE="$<TARGET_FILE:attrblocks>"
                                            $<$<BOOL:${AB_SANITIZE}>:AB_SANITIZED>)
add_dependencies(app_tests attrblocks)
