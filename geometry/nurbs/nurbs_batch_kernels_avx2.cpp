// The batch kernels built with -mavx2 -mfma (FMA contraction), used when the CPU has AVX2 and FMA.
#define AB_BATCH_KERNELS_NAME batchKernelsAvx2
#define AB_BATCH_KERNELS_ISA BatchIsa::Avx2
#include "geometry/nurbs/internal/nurbs_batch_kernels.inc"
