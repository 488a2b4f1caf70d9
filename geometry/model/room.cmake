# model: the Surface interface every kind answers, SurfaceModel (faces, trims, B-rep edges), the geometric
# attributes of a sample and their bulk evaluation, the scalar-field interface, model sizes.
ab_geometry_room(model
  PUBLIC_HEADERS attribute_catalogue.h attribute_sampler.h attributes.h gpu_encoding.h model_size.h scalar_field.h surface.h surface_model.h
  SOURCES attribute_catalogue.cpp attribute_sampler.cpp attributes.cpp model_size.cpp surface.cpp)
