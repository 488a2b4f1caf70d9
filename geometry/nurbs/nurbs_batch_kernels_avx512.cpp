// The batch kernels built with AVX-512 (F, DQ, VL; 512-bit vectors preferred, FMA contraction), used when
// the CPU has them.
#define AB_BATCH_KERNELS_NAME batchKernelsAvx512
#define AB_BATCH_KERNELS_ISA BatchIsa::Avx512
#include "geometry/nurbs/internal/nurbs_batch_kernels.inc"
