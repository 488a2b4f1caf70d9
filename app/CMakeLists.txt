# app: the attrblocks executable (CLI subcommands; later the interactive viewer). Wires every layer.
# ab_app: every subcommand and the viewer, as a library, so that tests can drive pieces of them (e.g. the
# viewer's panels in an ImGui context without a window); the executable is main.cpp on top.
add_library(ab_app STATIC
  attribute_records.cpp
  cli_values.cpp
  continuity_command.cpp
  edit_command.cpp
  edit_options.cpp
  export_command.cpp
  huge_pages.cpp
  info_command.cpp
  model_info.cpp
  pick_command.cpp
  pick_record.cpp
  png_output.cpp
  probe_command.cpp
  progress_line.cpp
  render_command.cpp
  samples_command.cpp
  scene_fields.cpp
  scene_model.cpp
  view_command.cpp
  viewer/edit_input.cpp
  viewer/edit_overlay.cpp
  viewer/edit_panel.cpp
  viewer/edit_session.cpp
  viewer/orbit_camera.cpp
  viewer/progress_bar.cpp
  viewer/viewer_app.cpp
  viewer/viewer_files.cpp
  viewer/viewer_input.cpp
  viewer/viewer_panels.cpp
  viewer/viewer_picture.cpp
  viewer/viewer_state.cpp
)
target_link_libraries(ab_app PUBLIC ab_io ab_geometry ab_render ab_stb CLI11::CLI11 nlohmann_json::nlohmann_json)
add_executable(attrblocks main.cpp)
target_link_libraries(attrblocks PRIVATE ab_app)
set_target_properties(attrblocks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Debian's libimgui-dev: one static library with the GLFW and OpenGL 3 backends included.
find_package(glfw3 3.3 REQUIRED)
find_library(IMGUI_LIBRARY NAMES imgui REQUIRED)
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
add_library(ab_imgui INTERFACE)
target_include_directories(ab_imgui SYSTEM INTERFACE ${IMGUI_INCLUDE_DIR} ${IMGUI_INCLUDE_DIR}/backends)
target_link_libraries(ab_imgui INTERFACE ${IMGUI_LIBRARY} glfw ${CMAKE_DL_LIBS})
target_link_libraries(ab_app PUBLIC ab_imgui)
