# attrblocks_bench: Google Benchmark cases, each with its OpenCASCADE peer in the same binary where OCCT can
# do the same work (see BENCHMARKS.md and scripts/bench). Shares the seeded test surfaces and the OCCT
# converter with tests/geometry.
find_package(benchmark REQUIRED)
add_executable(attrblocks_bench
  bench_main.cpp
  field_bench.cpp
  inversion_bench.cpp
  nurbs_bench.cpp
  product_bench.cpp
  subdiv_bench.cpp
  subdiv_osd_bench.cpp
  tessellation_bench.cpp
  ${PROJECT_SOURCE_DIR}/tests/geometry/occt_peer.cpp
  ${PROJECT_SOURCE_DIR}/tests/geometry/test_surfaces.cpp
  ${PROJECT_SOURCE_DIR}/tests/io/mesh_welding.cpp
)
target_compile_definitions(attrblocks_bench PRIVATE AB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(attrblocks_bench PRIVATE ab_geometry ab_io ab_occt benchmark::benchmark ab_common)
set_target_properties(attrblocks_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)
# Frame benchmarks when the render library is part of the build.
if(TARGET ab_render)
  target_sources(attrblocks_bench PRIVATE render_bench.cpp edit_bench.cpp pick_bench.cpp gpu_bench.cpp gpu_accuracy.cpp
    gpu_report.cpp ${PROJECT_SOURCE_DIR}/tests/render/shared_cases.cpp)
  target_link_libraries(attrblocks_bench PRIVATE ab_render ab_app)
  target_compile_definitions(attrblocks_bench PRIVATE AB_BENCH_RENDER)
endif()

# Smoke test: every case once at tiny sizes (benchmark 1.7 takes --benchmark_min_time in seconds as a plain
# number), so the benchmarks keep building and their OCCT cross-checks keep passing.
if(AB_BUILD_TESTS)
  add_test(NAME benchmarks.smoke COMMAND attrblocks_bench --smoke --benchmark_min_time=0.0001)
endif()

# The GPU bundle (scripts/gpu-bundle, scripts/run-gpu.sh): packs this build's binaries (no second build),
# unpacks, checks the libraries with ldd and runs `run-gpu.sh --quick` in a bare environment (llvmpipe here).
if(AB_BUILD_TESTS AND TARGET ab_render)
  add_test(NAME gpu_bundle.quick_run
           COMMAND ${PROJECT_SOURCE_DIR}/tests/bundle/bundle_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(gpu_bundle.quick_run PROPERTIES LABELS gpu_bundle TIMEOUT 300 RUN_SERIAL TRUE)
endif()

# OpenSubdiv's own pipeline on an OBJ, the peer of scripts/subdiv-growth's cost-growth table (no attrblocks code).
add_executable(subdiv_peer_pipeline subdiv_peer_pipeline.cpp)
target_link_libraries(subdiv_peer_pipeline PRIVATE opensubdiv_cpu ab_common)
set_target_properties(subdiv_peer_pipeline PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)
