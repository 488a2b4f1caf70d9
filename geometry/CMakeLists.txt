# geometry: surfaces, evaluation, attributes, spatial queries (Embree). Uses base and kernels; knows nothing
# of io, render or GL.
find_package(embree 3 REQUIRED)
# CGAL (header-only; Constrained_Delaunay_triangulation_2) is compiled in uv_triangulation.cpp only, in a
# library of its own so that its flags (-frounding-math) stay off the evaluation code.
find_package(CGAL REQUIRED)
add_library(ab_uv_triangulation STATIC uv_triangulation.cpp)
target_link_libraries(ab_uv_triangulation PUBLIC glm::glm ab_common PRIVATE CGAL::CGAL)
add_library(ab_geometry
  attribute_sampler.cpp
  attributes.cpp
  brep_face_mesh.cpp
  closest_point.cpp
  reference_distance.cpp
  sample_field.cpp
  nurbs_batch.cpp
  nurbs_edit.cpp
  nurbs_surface.cpp
  surface.cpp
  overlay_lines.cpp
  reparam_nurbs_surface.cpp
  continuity.cpp
  continuity_brep.cpp
  line_maximum.cpp
  model_size.cpp
  subdiv_surface.cpp
  surface_newton.cpp
  tessellation.cpp
  tessellation_density.cpp
  trim_region.cpp
  triangle_index.cpp
)
target_link_libraries(ab_geometry PUBLIC ab_base ab_kernels glm::glm Threads::Threads PRIVATE opensubdiv_cpu OpenMeshCore ab_uv_triangulation
                                                                                        embree)
include(${CMAKE_CURRENT_SOURCE_DIR}/nurbs_batch_kernels.cmake)
