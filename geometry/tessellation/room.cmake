# tessellation: a model as one triangle mesh with (face, u, v) and attribute values per vertex: the density
# plan, the per-face grids, the watertight B-rep face mesher, and the overlay lines drawn over it.
ab_geometry_room(tessellation
  PUBLIC_HEADERS overlay_lines.h tessellation.h
  PRIVATE_HEADERS internal/brep_face_mesh.h internal/brep_mesh_shared.h internal/tessellation_candidates.h
    internal/tessellation_density.h internal/tessellation_mesh.h
  SOURCES brep_edges.cpp brep_face_mesh.cpp overlay_lines.cpp tessellation.cpp tessellation_candidates.cpp
    tessellation_density.cpp tessellation_mesh.cpp)
