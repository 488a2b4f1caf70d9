# libFuzzer targets (configure with clang and -DAB_FUZZ=ON; scripts/fuzz does it in build-fuzz/). Our
# libraries are built with -fsanitize=fuzzer-no-link,address,undefined, the targets link the fuzzer.
# Each target also becomes the CTest test fuzz-smoke.NAME (label fuzz-smoke, `./scripts/fuzz --smoke`): 20 s
# over its seed corpus in tests/fuzz/corpus/CORPUS (read only; new inputs go to build-fuzz/smoke/CORPUS, findings to smoke/CORPUS-findings),
# with the sanitizer options of scripts/fuzz and a fixed mutation seed (-seed=1: the same build mutates the
# same way, so CI does not fail at random; the campaign explores). Any crash, leak, UB report, 30 s hang or
# 3 GB RSS fails it. Every finding joins the seed corpus, so the smoke replays it first.
set(AB_FUZZ_SMOKE_SECONDS 20 CACHE STRING "Seconds each fuzz-smoke test fuzzes")
function(ab_add_fuzzer name)
  cmake_parse_arguments(F "" "CORPUS" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS} ab_common)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(work ${CMAKE_BINARY_DIR}/smoke/${F_CORPUS})
  add_test(NAME fuzz-smoke.${name}
           COMMAND sh -c "rm -rf '${work}' '${work}-findings' && mkdir -p '${work}' '${work}-findings' && exec \"$0\" \"$@\""
                   $<TARGET_FILE:${name}> -seed=1 -max_total_time=${AB_FUZZ_SMOKE_SECONDS} -timeout=30 -rss_limit_mb=3072
                   -max_len=65536 -print_final_stats=1 -artifact_prefix=${work}-findings/ ${work}
                   ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/${F_CORPUS})
  set_tests_properties(fuzz-smoke.${name} PROPERTIES LABELS fuzz-smoke TIMEOUT 120
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/scripts/lsan.supp:print_suppressions=0;UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endfunction()

ab_add_fuzzer(fuzz_obj_freeform CORPUS obj_freeform SOURCES fuzz_obj_freeform.cpp LIBS ab_io)
ab_add_fuzzer(fuzz_mesh_reader CORPUS mesh SOURCES fuzz_mesh_reader.cpp LIBS ab_io)
ab_add_fuzzer(fuzz_cad_reader CORPUS cad SOURCES fuzz_cad_reader.cpp LIBS ab_io)
# The scene reader alone: the rest of render/ (GL, Embree) plays no part in reading a scene.
ab_add_fuzzer(fuzz_scene CORPUS scene
  SOURCES fuzz_scene.cpp ${PROJECT_SOURCE_DIR}/render/scene.cpp ${PROJECT_SOURCE_DIR}/render/scene_attributes.cpp
          ${PROJECT_SOURCE_DIR}/render/json_locations.cpp
          ${PROJECT_SOURCE_DIR}/render/ramps.cpp
  LIBS ab_geometry nlohmann_json::nlohmann_json glm::glm)
ab_add_fuzzer(fuzz_sample_file CORPUS sample SOURCES fuzz_sample_file.cpp LIBS ab_io)
