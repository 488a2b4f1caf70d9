# geometry: surfaces, evaluation, attributes. Knows nothing of io, render or GL.
add_library(ab_geometry
  attributes.cpp
  nurbs_surface.cpp
)
target_link_libraries(ab_geometry PUBLIC ab_common glm::glm Threads::Threads)
