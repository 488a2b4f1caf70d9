# Build of the batch evaluator's kernels (see geometry/nurbs_batch_kernels.h), included from
# geometry/CMakeLists.txt. Only value-preserving flags: no errno from sqrt and no trapping maths (so that
# the sqrt and select loops vectorise), and no FMA contraction (results must equal the reference path bit
# for bit). On x86-64 the kernels are also built for AVX2 and AVX-512 and picked at run time.
set(AB_BATCH_FLAGS -fno-math-errno -fno-trapping-math -ffp-contract=off)
target_sources(ab_geometry PRIVATE nurbs_batch_kernels_baseline.cpp)
set_source_files_properties(nurbs_batch_kernels_baseline.cpp PROPERTIES COMPILE_OPTIONS "${AB_BATCH_FLAGS}")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_sources(ab_geometry PRIVATE nurbs_batch_kernels_avx2.cpp nurbs_batch_kernels_avx512.cpp)
  set_source_files_properties(nurbs_batch.cpp PROPERTIES COMPILE_DEFINITIONS AB_BATCH_X86_KERNELS)
  set_source_files_properties(nurbs_batch_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "${AB_BATCH_FLAGS};-mavx2")
  set_source_files_properties(nurbs_batch_kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS
    "${AB_BATCH_FLAGS};-mavx512f;-mavx512dq;-mavx512vl;-mprefer-vector-width=512")
endif()
