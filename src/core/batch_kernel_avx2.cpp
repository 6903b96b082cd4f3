#define APFIELD_KERNEL_NAME run_lanes_avx2
#include "batch_kernel.inc"
