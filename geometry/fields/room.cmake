# fields: the non-geometric attributes: scattered samples interpolated by inverse-distance weighting
# (nanoflann) and the signed distance to a reference surface.
ab_geometry_room(fields
  PUBLIC_HEADERS reference_distance.h sample_field.h
  SOURCES reference_distance.cpp sample_field.cpp)
