#include "runtime/memory_policy.hpp"

#include <malloc.h>

namespace gnc::runtime {

void apply_memory_policy() {
  constexpr int kMmapThresholdBytes = 128 * 1024;
  ::mallopt(M_MMAP_THRESHOLD, kMmapThresholdBytes);  // setting it also turns the dynamic adjustment off
}

}  // namespace gnc::runtime
