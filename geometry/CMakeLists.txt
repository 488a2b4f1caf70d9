# geometry: surfaces, evaluation, attributes, tessellation and spatial queries. Uses base and kernels; knows
# nothing of io, render or GL. One library, built from rooms by concern (docs/architecture.md, "Rooms of
# geometry/"); each room's room.cmake lists its public headers (included from anywhere above), its private
# headers (under ROOM/internal/, included from that room and its tests only: tests/check_layering.cmake)
# and its sources.
find_package(embree 3 REQUIRED)
find_package(CGAL REQUIRED)

add_library(ab_geometry)
target_link_libraries(ab_geometry PUBLIC ab_base ab_kernels glm::glm Threads::Threads
                      PRIVATE opensubdiv_cpu OpenMeshCore embree)

# ab_geometry_room(NAME PUBLIC_HEADERS ... PRIVATE_HEADERS ... SOURCES ...): adds a room's files to ab_geometry.
# Headers are listed so that IDEs show them and the lists say which is which; only sources compile.
function(ab_geometry_room name)
  cmake_parse_arguments(R "" "" "PUBLIC_HEADERS;PRIVATE_HEADERS;SOURCES" ${ARGN})
  foreach(h ${R_PRIVATE_HEADERS})
    if(NOT h MATCHES "^internal/")
      message(FATAL_ERROR "geometry/${name}: private header ${h} must live under ${name}/internal/")
    endif()
  endforeach()
  list(TRANSFORM R_PUBLIC_HEADERS PREPEND ${name}/)
  list(TRANSFORM R_PRIVATE_HEADERS PREPEND ${name}/)
  list(TRANSFORM R_SOURCES PREPEND ${name}/)
  target_sources(ab_geometry PRIVATE ${R_SOURCES} ${R_PUBLIC_HEADERS} ${R_PRIVATE_HEADERS})
endfunction()

# The rooms, from the bottom (each includes only those before it; tests/check_layering.cmake checks it):
# model <- nurbs, subdiv, brep <- tessellation <- analysis <- fields.
include(model/room.cmake)
include(nurbs/room.cmake)
include(subdiv/room.cmake)
include(brep/room.cmake)
include(tessellation/room.cmake)
include(analysis/room.cmake)
include(fields/room.cmake)
