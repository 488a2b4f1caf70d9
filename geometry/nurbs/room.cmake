# nurbs: exact rational NURBS (Piegl & Tiller), the half-angle reparameterized CAD faces, offsets of both, the batch
# evaluator and its SIMD kernels, control-point and knot editing, and their GPU encoding.
ab_geometry_room(nurbs
  PUBLIC_HEADERS nurbs_batch.h nurbs_edit.h nurbs_surface.h offset_surface.h reparam_nurbs_surface.h
  PRIVATE_HEADERS internal/nurbs_batch_kernels.h internal/nurbs_batch_kernels.inc
  SOURCES nurbs_batch.cpp nurbs_edit.cpp nurbs_gpu.cpp nurbs_surface.cpp offset_surface.cpp reparam_nurbs_surface.cpp)

# The batch kernels (internal/nurbs_batch_kernels.h): no errno from sqrt and no trapping maths (so that the
# sqrt and select loops vectorise), and FMA contraction where the target has FMA (the contract is agreement
# with the reference path to 1e-14 relative, not its bits; no -ffast-math: NaN tests and the order of sums
# stay as written). On x86-64 they are also built for AVX2 + FMA and AVX-512 and picked at run time.
# -Wno-psabi: the kernels pass 64-byte vectors between internal functions, whose ABI nothing outside sees.
set(AB_BATCH_FLAGS -fno-math-errno -fno-trapping-math -ffp-contract=fast -Wno-psabi)
target_sources(ab_geometry PRIVATE nurbs/nurbs_batch_kernels_baseline.cpp)
set_source_files_properties(nurbs/nurbs_batch_kernels_baseline.cpp PROPERTIES COMPILE_OPTIONS "${AB_BATCH_FLAGS}")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_sources(ab_geometry PRIVATE nurbs/nurbs_batch_kernels_avx2.cpp nurbs/nurbs_batch_kernels_avx512.cpp)
  set_source_files_properties(nurbs/nurbs_batch.cpp PROPERTIES COMPILE_DEFINITIONS AB_BATCH_X86_KERNELS)
  set_source_files_properties(nurbs/nurbs_batch_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS
    "${AB_BATCH_FLAGS};-mavx2;-mfma")
  set_source_files_properties(nurbs/nurbs_batch_kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS
    "${AB_BATCH_FLAGS};-mavx512f;-mavx512dq;-mavx512vl;-mprefer-vector-width=512")
endif()
