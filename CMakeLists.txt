cmake_minimum_required(VERSION 3.20)
project(attrblocks VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AB_WERROR "Treat warnings as errors (on in CI)" OFF)
option(AB_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(AB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AB_BUILD_BENCHMARKS "Build the Google Benchmark binary" ON)
option(AB_FUZZ "Build only the libraries and the libFuzzer targets of tests/fuzz (clang; scripts/fuzz)" OFF)
if(AB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AB_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
  set(AB_SANITIZE ON)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Compiler warnings for our own targets only (third-party headers come in as SYSTEM).
add_library(warnings INTERFACE)
# -Wno-restrict: GCC 12 reports false positives on std::string concatenation at -O2 (GCC bug 105329).
target_compile_options(warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${AB_WERROR}>:-Werror>
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

add_library(sanitize INTERFACE)
if(AB_SANITIZE)
  # -fno-sanitize-recover: undefined behaviour stops the test that hits it instead of scrolling by.
  target_compile_options(sanitize INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=undefined
                         -fno-omit-frame-pointer)
  target_link_options(sanitize INTERFACE -fsanitize=address,undefined)
endif()
if(AB_FUZZ)
  target_compile_options(sanitize INTERFACE -fsanitize=fuzzer-no-link)
endif()

# Everything our libraries share: include root at the repository top, warnings, sanitizers.
add_library(ab_common INTERFACE)
target_include_directories(ab_common INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(ab_common INTERFACE warnings sanitize)

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
# Debian's OpenSubdivConfig.cmake names static libraries the package does not ship, so find the
# shared library directly and wrap it in an imported target of our own.
find_library(OSD_CPU_LIBRARY NAMES osdCPU REQUIRED)
find_path(OSD_INCLUDE_DIR opensubdiv/bfr/surface.h REQUIRED)
add_library(opensubdiv_cpu INTERFACE)
target_include_directories(opensubdiv_cpu SYSTEM INTERFACE ${OSD_INCLUDE_DIR})
target_link_libraries(opensubdiv_cpu INTERFACE ${OSD_CPU_LIBRARY})
# libosdGPU: only for Osd::GLSLPatchShaderSource (the GLSL patch basis of exact mode; no GL calls).
find_library(OSD_GPU_LIBRARY NAMES osdGPU REQUIRED)
add_library(opensubdiv_gpu INTERFACE)
target_link_libraries(opensubdiv_gpu INTERFACE opensubdiv_cpu ${OSD_GPU_LIBRARY})
find_package(OpenMesh REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenCASCADE REQUIRED)

# OpenCASCADE's exported targets carry its include directory; mark it SYSTEM so -Wpedantic stays ours.
set(AB_OCCT_LIBS TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKPrim TKShHealing
    TKMesh TKXSBase TKIGES TKSTEP TKSTEPBase TKSTEPAttr TKSTEP209 TKBO TKBool TKFillet TKOffset)
add_library(ab_occt INTERFACE)
target_include_directories(ab_occt SYSTEM INTERFACE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(ab_occt INTERFACE ${AB_OCCT_LIBS})

add_subdirectory(base)
add_subdirectory(kernels)
add_subdirectory(geometry)
add_subdirectory(io)
if(AB_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
add_subdirectory(app)
option(AB_BUILD_PYTHON "Build the attrblocks Python module into build/python (pybind11)" ON)
if(AB_BUILD_PYTHON AND NOT AB_SANITIZE)  # a sanitized module would need the runtime preloaded into Python
  add_subdirectory(python)
endif()

if(AB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AB_BUILD_BENCHMARKS AND EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()
