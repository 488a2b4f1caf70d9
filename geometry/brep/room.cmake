# brep: what trimmed CAD faces add to a surface: the trim region in (u,v) (inside tests, nearest loop
# points) and the constrained Delaunay triangulation in (u,v) that the watertight mesher builds on.
ab_geometry_room(brep
  PUBLIC_HEADERS trim_region.h uv_triangulation.h
  SOURCES trim_region.cpp)
# CGAL (header-only; Constrained_Delaunay_triangulation_2) is compiled in uv_triangulation.cpp only, in a
# library of its own so that its flags (-frounding-math) stay off the evaluation code.
add_library(ab_uv_triangulation STATIC brep/uv_triangulation.cpp)
target_link_libraries(ab_uv_triangulation PUBLIC glm::glm ab_common PRIVATE CGAL::CGAL)
target_link_libraries(ab_geometry PRIVATE ab_uv_triangulation)
