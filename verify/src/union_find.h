#pragma once
// Internal to verify/: the one union-find of the oracle (components of corner sets in method M, of
// cross-section pieces and boundary regions in method C, of PL subcomplexes, of the vertices of a
// grid or a mesh). Path halving, no ranks. The first 64 elements live inline, so the many small
// sets of the per-cell code never allocate; larger sets (grids, meshes) spill into a vector.
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace tptd::verify::detail {

class UnionFind {
 public:
  // Elements 0 .. n-1, each in a set of its own.
  explicit UnionFind(std::size_t n = 0) {
    if (n > kInline) heap_.reserve(n - kInline);
    for (std::size_t i = 0; i < n; ++i) add();
  }
  // A new element in a set of its own; returns it.
  std::size_t add() {
    if (size_ == std::numeric_limits<std::uint32_t>::max())
      throw std::length_error("union-find: more than 2^32 - 1 elements");
    const auto x = std::uint32_t(size_);
    if (size_ < kInline) inline_[size_] = x;
    else heap_.push_back(x);
    return size_++;
  }
  std::size_t size() const { return size_; }
  std::size_t find(std::size_t x) {
    while (parent(x) != x) {
      std::uint32_t& p = parent(x);
      p = parent(p);
      x = p;
    }
    return x;
  }
  // Merges the sets of a and b; false when they were one set already.
  bool unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent(a) = std::uint32_t(b);
    return true;
  }
  // The number of sets.
  std::size_t count() {
    std::size_t n = 0;
    for (std::size_t x = 0; x < size_; ++x) n += find(x) == x;
    return n;
  }

 private:
  static constexpr std::size_t kInline = 64;
  std::uint32_t& parent(std::size_t x) { return x < kInline ? inline_[x] : heap_[x - kInline]; }
  std::array<std::uint32_t, kInline> inline_;
  std::vector<std::uint32_t> heap_;  // the parents of elements kInline, kInline + 1, ...
  std::size_t size_ = 0;
};

}  // namespace tptd::verify::detail
