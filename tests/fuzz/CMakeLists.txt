# libFuzzer targets (configure with clang and -DAB_FUZZ=ON; scripts/fuzz does it in build-fuzz/). Our
# libraries are built with -fsanitize=fuzzer-no-link,address,undefined, the targets link the fuzzer.
function(ab_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS} ab_common)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

ab_add_fuzzer(fuzz_obj_freeform SOURCES fuzz_obj_freeform.cpp LIBS ab_io)
ab_add_fuzzer(fuzz_mesh_reader SOURCES fuzz_mesh_reader.cpp LIBS ab_io)
ab_add_fuzzer(fuzz_cad_reader SOURCES fuzz_cad_reader.cpp LIBS ab_io)
# The scene reader alone: the rest of render/ (GL, Embree) plays no part in reading a scene.
ab_add_fuzzer(fuzz_scene
  SOURCES fuzz_scene.cpp ${PROJECT_SOURCE_DIR}/render/scene.cpp ${PROJECT_SOURCE_DIR}/render/json_locations.cpp
          ${PROJECT_SOURCE_DIR}/render/ramps.cpp
  LIBS ab_geometry nlohmann_json::nlohmann_json glm::glm)
ab_add_fuzzer(fuzz_sample_file SOURCES fuzz_sample_file.cpp LIBS ab_io)
