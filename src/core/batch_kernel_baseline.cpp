#define APFIELD_KERNEL_NAME run_lanes_baseline
#include "batch_kernel.inc"
