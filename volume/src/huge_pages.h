#pragma once
// Capacity for the large output arrays, which are written once, front to back.
#include <algorithm>
#include <cstddef>
#include <new>
#include <stdexcept>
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

// Capacity for about `more` elements after v's present ones (10% spare), growing at least 1.5x
// when it grows; when that much cannot be had (std::bad_alloc, or past max_size()), just room for
// `need` more.
template <class T>
void reserve_ahead(std::vector<T>& v, double more, std::size_t need = 0) {
  const double want = double(v.size()) + more * 1.1;
  if (want <= double(v.capacity())) {
    if (need > v.capacity() - v.size()) reserve_huge(v, v.size() + need);
    return;
  }
  try {
    if (!(want < double(v.max_size()))) throw std::length_error("reserve_ahead");
    reserve_huge(v, std::max(std::size_t(want) + 1024, v.capacity() + v.capacity() / 2));
  } catch (const std::bad_alloc&) {
    reserve_huge(v, v.size() + need);
  } catch (const std::length_error&) {
    reserve_huge(v, v.size() + need);
  }
}

}  // namespace tptd::volume
