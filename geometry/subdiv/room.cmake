# subdiv: faces of Catmull-Clark / Loop / bilinear control meshes on their limit surface (OpenSubdiv), the
# control mesh's edges, and their GPU encoding (Bezier patches, OpenSubdiv's patch table).
ab_geometry_room(subdiv
  PUBLIC_HEADERS control_mesh_edges.h subdiv_bfr.h subdiv_surface.h
  PRIVATE_HEADERS internal/subdiv_limit.h
  SOURCES subdiv_batch.cpp subdiv_bfr.cpp subdiv_gpu.cpp subdiv_limit.cpp subdiv_surface.cpp)
