#include "core/model/HugePages.h"

#include <sys/mman.h>

#include <cstdint>

namespace ghostlab {

void adviseHugePages(const void* data, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  if (!data || bytes < 2 * kHuge) return;
  const std::uintptr_t begin = (std::uintptr_t(data) + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t end = (std::uintptr_t(data) + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // advice: a failure is harmless
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace ghostlab
