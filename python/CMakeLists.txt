# python: the attrblocks Python module (pybind11, numpy at run time), a thin layer over the libraries of the
# executable. Built into build/python/ for Debian's /usr/bin/python3 (whose packages provide pybind11, numpy,
# pytest, meshio, ...); import it with PYTHONPATH=build/python. Python_EXECUTABLE picks another interpreter.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module REQUIRED)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

pybind11_add_module(ab_python MODULE module.cpp model_binding.cpp scene_binding.cpp)
target_link_libraries(ab_python PRIVATE ab_app ab_common)
set_target_properties(ab_python PROPERTIES OUTPUT_NAME attrblocks LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
# Our static libraries end up in a shared object: they need position-independent code.
set_target_properties(ab_geometry ab_uv_triangulation ab_io ab_render ab_app PROPERTIES POSITION_INDEPENDENT_CODE ON)
