// The batch kernels for the compiler's baseline target (SSE2 on x86-64; any other architecture).
#define AB_BATCH_KERNELS_NAME batchKernelsBaseline
#define AB_BATCH_KERNELS_ISA BatchIsa::Baseline
#include "geometry/nurbs/internal/nurbs_batch_kernels.inc"
