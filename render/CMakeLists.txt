# render: scenes, ramps, the GL renderer (EGL headless), the CPU reference renderer (Embree through
# geometry's TriangleIndex), the picker, legends.
# Uses geometry and shaders, never io: the app loads models and hands them over.
add_subdirectory(${PROJECT_SOURCE_DIR}/shaders ${PROJECT_BINARY_DIR}/shaders)

find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glfw3 3.3 REQUIRED)
find_library(STB_LIBRARY NAMES stb REQUIRED)
find_path(STB_INCLUDE_DIR stb_truetype.h PATH_SUFFIXES stb REQUIRED)
add_library(ab_stb INTERFACE)
target_include_directories(ab_stb SYSTEM INTERFACE ${STB_INCLUDE_DIR})
target_link_libraries(ab_stb INTERFACE ${STB_LIBRARY})

add_library(ab_render
  attribute_display.cpp
  auto_range.cpp
  camera.cpp
  cpu_renderer.cpp
  default_scene.cpp
  gl_context.cpp
  gl_framebuffer.cpp
  gl_program.cpp
  gl_renderer.cpp
  json_locations.cpp
  legend.cpp
  lens_footprint.cpp
  picking.cpp
  prepared_scene.cpp
  ramps.cpp
  range_samples.cpp
  raster_fragment.cpp
  scene.cpp
  scene_attributes.cpp
  scene_bands.cpp
  scene_renderer.cpp
  scene_writer.cpp
  visible_triangles.cpp
  window_context.cpp
)
target_link_libraries(ab_render
  PUBLIC ab_geometry ab_shaders
  PRIVATE OpenGL::OpenGL OpenGL::EGL glfw opensubdiv_gpu ab_stb nlohmann_json::nlohmann_json Threads::Threads)
# Where the legends find their font (fonts-dejavu-core).
target_compile_definitions(ab_render PRIVATE AB_LEGEND_FONT="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
