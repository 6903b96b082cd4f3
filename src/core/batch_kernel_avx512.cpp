#define APFIELD_KERNEL_NAME run_lanes_avx512
#include "batch_kernel.inc"
