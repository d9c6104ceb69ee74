#pragma once
// Internal to verify/: the one union-find of the oracle (components of corner sets in method M, of
// cross-section pieces and boundary regions in method C, of PL subcomplexes, of the vertices of a
// grid or a mesh). Path halving, no ranks. Up to 64 elements live inline, so the many small sets
// of the per-cell code never allocate; larger sets (grids, meshes) live in a vector.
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
    check_size(n);
    if (n > kInline) {
      heap_.resize(n);
      data_ = heap_.data();
    }
    for (std::size_t i = 0; i < n; ++i) data_[i] = std::uint32_t(i);
    size_ = n;
  }
  UnionFind(const UnionFind&) = delete;  // data_ points into this object
  UnionFind& operator=(const UnionFind&) = delete;

  // A new element in a set of its own; returns it.
  std::size_t add() {
    check_size(size_ + 1);
    const auto x = std::uint32_t(size_);
    if (data_ == inline_.data() && size_ < kInline) {
      inline_[size_] = x;
    } else {
      if (data_ == inline_.data()) heap_.assign(inline_.begin(), inline_.end());
      heap_.push_back(x);
      data_ = heap_.data();
    }
    return size_++;
  }
  std::size_t size() const { return size_; }
  std::size_t find(std::size_t x) {
    while (data_[x] != x) x = data_[x] = data_[data_[x]];
    return x;
  }
  // Merges the sets of a and b; false when they were one set already.
  bool unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    data_[a] = std::uint32_t(b);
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
  static void check_size(std::size_t n) {
    if (n > std::numeric_limits<std::uint32_t>::max())
      throw std::length_error("union-find: more than 2^32 - 1 elements");
  }
  std::array<std::uint32_t, kInline> inline_;
  std::vector<std::uint32_t> heap_;  // every parent, once there are more than kInline elements
  std::uint32_t* data_ = inline_.data();
  std::size_t size_ = 0;
};

}  // namespace tptd::verify::detail
