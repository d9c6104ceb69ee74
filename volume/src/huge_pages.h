#pragma once
// Capacity for the large output arrays, which are written once, front to back.
#include <cstddef>
#include <vector>

namespace tptd::volume {

// Advises transparent huge pages (fewer page faults) on [begin, end) when it spans more than 4 MiB
// of whole 2 MiB pages; a hint only, nothing observable changes with or without it.
void advise_huge_pages(const void* begin, const void* end);

// v.reserve(n), then huge pages for the part of the reservation that is still untouched.
template <class T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
  if (n <= v.capacity()) return;
  v.reserve(n);
  advise_huge_pages(v.data() + v.size(), v.data() + v.capacity());
}

}  // namespace tptd::volume
