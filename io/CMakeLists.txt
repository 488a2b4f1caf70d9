# io: file readers and writers. Uses geometry; OpenMesh and OpenCASCADE types stay inside this folder.
add_library(ab_io
  atomic_file.cpp
  cad_face.cpp
  cad_isolated_reader.cpp
  cad_model_codec.cpp
  cad_reader.cpp
  cad_topology.cpp
  export_csv.cpp
  export_files.cpp
  export_ply.cpp
  export_vtu.cpp
  isolated_call.cpp
  mesh_header_check.cpp
  mesh_reader.cpp
  model_loader.cpp
  obj_freeform.cpp
  obj_rewrite.cpp
  obj_subdiv_tags.cpp
  ply_check.cpp
  sample_file.cpp
  sample_ply.cpp
)
target_link_libraries(ab_io PUBLIC ab_geometry PRIVATE OpenMeshCore ab_occt)
