# app: the attrblocks executable (CLI subcommands; later the interactive viewer). Wires every layer.
add_executable(attrblocks
  main.cpp
  attribute_records.cpp
  cli_values.cpp
  export_command.cpp
  info_command.cpp
  pick_command.cpp
  pick_record.cpp
  probe_command.cpp
  render_command.cpp
  scene_model.cpp
)
target_link_libraries(attrblocks PRIVATE ab_io ab_geometry CLI11::CLI11 nlohmann_json::nlohmann_json)
target_link_libraries(attrblocks PRIVATE ab_render ab_stb)
set_target_properties(attrblocks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
