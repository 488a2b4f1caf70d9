# shaders: GLSL sources embedded at build time. Each file below becomes a raw string literal in the
# generated header shaders/embedded.h (ab::shaders::kName), rebuilt when a source changes. The kernels/
# headers are also plain C++ headers (glsl_compat.h switches the dialect), so geometry, the CPU renderer
# and the tests run the same basis, attribute and lens code as the fragment stage.
set(AB_SHADER_SOURCES
  ../kernels/glsl_compat.h
  ../kernels/attribute_codes.h
  ../kernels/gpu_layout.h
  ../kernels/nurbs_basis.h
  ../kernels/patch_eval.h
  ../kernels/attribute_formulas.h
  ../kernels/offset_eval.h
  ../kernels/nurbs_eval.h
  ../kernels/attribute_blocks.h
  buffers.glsl
  blocks.vert
  blocks.frag
  shared_test.comp
  kernels_test.comp
)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(gen_header ${gen_dir}/shaders/embedded.h)
set(abs_sources "")
foreach(s ${AB_SHADER_SOURCES})
  list(APPEND abs_sources ${CMAKE_CURRENT_SOURCE_DIR}/${s})
endforeach()
add_custom_command(
  OUTPUT ${gen_header}
  COMMAND ${CMAKE_COMMAND} -DOUT=${gen_header} "-DSOURCES=${abs_sources}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${abs_sources} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding GLSL sources"
  VERBATIM)
add_custom_target(ab_shaders_embed DEPENDS ${gen_header})

add_library(ab_shaders INTERFACE)
target_include_directories(ab_shaders INTERFACE ${gen_dir})
target_link_libraries(ab_shaders INTERFACE ab_kernels)
add_dependencies(ab_shaders ab_shaders_embed)
