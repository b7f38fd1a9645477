// 8-lane AVX2 kernel; called only when __builtin_cpu_supports("avx2").
#include "nodes/sequence/align_kernel.h"

#if defined(__x86_64__) || defined(__i386__)
#pragma GCC push_options
#pragma GCC target("avx2")
#define ALIGN_KERNEL_BYTES 32
#define ALIGN_KERNEL_ROWS 6
#define ALIGN_KERNEL_NAME run_group_avx2
#include "nodes/sequence/align_kernel_impl.h"
#pragma GCC pop_options
#else
namespace grounded::sequence::detail {
void run_group_avx2(const GroupJob&) {}  // never dispatched off x86
}  // namespace grounded::sequence::detail
#endif
