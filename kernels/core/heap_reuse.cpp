#include "kernels/core/heap_reuse.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace gp {

void retain_freed_memory() {
#if defined(__GLIBC__)
  // Blocks up to 32 MB (glibc's largest mmap threshold on 64-bit) from the heap; setting the
  // thresholds also turns off glibc's dynamic adjustment of them. Blocks above 32 MB (systems
  // of millions of particles) stay mmapped: their faults are small beside the work on them.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);  // trim the heap top only past 1 GB free
#endif
}

}  // namespace gp
