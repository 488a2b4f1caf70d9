# io: file readers and writers. Uses geometry; OpenMesh and OpenCASCADE types stay inside this folder.
add_library(ab_io
  model_loader.cpp
  obj_freeform.cpp
)
target_link_libraries(ab_io PUBLIC ab_geometry PRIVATE OpenMeshCore ab_occt)
