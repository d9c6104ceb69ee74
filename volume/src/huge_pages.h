#pragma once
// Capacity for the large output arrays, which are written once, front to back.
#include <cstddef>
#include <vector>

namespace tptd::volume {

// Advises transparent huge pages (fewer page faults) on [begin, end) when it spans more than 4 MiB
// of whole 2 MiB pages; a hint only, nothing observable changes with or without it.
void advise_huge_pages(const void* begin, const void* end);

// v.reserve(n) with huge pages advised on the whole new array before v's elements are copied into
// it (std::vector::reserve would copy them into small pages first: one page fault per 4 KiB).
template <class T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
  if (n <= v.capacity()) return;
  std::vector<T> bigger;
  bigger.reserve(n);
  advise_huge_pages(bigger.data(), bigger.data() + bigger.capacity());
  bigger.insert(bigger.end(), v.begin(), v.end());
  v.swap(bigger);
}

}  // namespace tptd::volume
