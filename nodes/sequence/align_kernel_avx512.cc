// 16-lane AVX-512F kernel; called only when __builtin_cpu_supports("avx512f").
#include "nodes/sequence/align_kernel.h"

#if defined(__x86_64__) || defined(__i386__)
#pragma GCC push_options
#pragma GCC target("avx512f")
#define ALIGN_KERNEL_BYTES 64
#define ALIGN_KERNEL_ROWS 8
#define ALIGN_KERNEL_NAME run_group_avx512
#include "nodes/sequence/align_kernel_impl.h"
#pragma GCC pop_options
#else
namespace grounded::sequence::detail {
void run_group_avx512(const GroupJob&) {}  // never dispatched off x86
}  // namespace grounded::sequence::detail
#endif
