# analysis: questions asked of a whole model: continuity across knot lines and shared edges, closest points
# (Embree point queries and Newton on the exact surface), the triangle index behind them, and the chordal error
# a tessellation achieves.
ab_geometry_room(analysis
  PUBLIC_HEADERS chordal_error.h closest_point.h continuity.h surface_newton.h triangle_index.h
  PRIVATE_HEADERS internal/continuity_line.h internal/line_maximum.h
  SOURCES chordal_error.cpp closest_point.cpp continuity.cpp continuity_brep.cpp continuity_mesh.cpp line_maximum.cpp
          surface_newton.cpp triangle_index.cpp)
