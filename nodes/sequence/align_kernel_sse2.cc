// 4-lane kernel. No target pragma: on x86-64 this is the SSE2 baseline that
// every CPU has; elsewhere GCC lowers the vectors to the native SIMD or scalar.
#include "nodes/sequence/align_kernel.h"

#define ALIGN_KERNEL_BYTES 16
#define ALIGN_KERNEL_ROWS 4
#define ALIGN_KERNEL_NAME run_group_sse2
#include "nodes/sequence/align_kernel_impl.h"
