#include "huge_pages.h"

#include <sys/mman.h>

#include <cstdint>

namespace tptd::volume {

void advise_huge_pages(const void* begin, const void* end) {
  const std::uintptr_t page = std::uintptr_t(1) << 21;
  std::uintptr_t b = reinterpret_cast<std::uintptr_t>(begin);
  std::uintptr_t e = reinterpret_cast<std::uintptr_t>(end);
  b = (b + page - 1) & ~(page - 1);
  e &= ~(page - 1);
  if (e > b + (std::uintptr_t(4) << 20)) madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
}

}  // namespace tptd::volume
