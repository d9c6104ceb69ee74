#pragma once
// Internal to verify/: the one union-find of the oracle (components of corner sets in method M, of
// cross-section pieces and boundary regions in method C, of PL subcomplexes). Path halving, no
// ranks, storage inline: the sets here have at most a few dozen elements (a PL mesh at most 32
// vertices, method C's cross-section pieces at most 30 components per sign).
#include <array>
#include <stdexcept>

namespace tptd::verify::detail {

class UnionFind {
 public:
  static constexpr int kCapacity = 64;

  // Elements 0 .. n-1, each in a set of its own.
  explicit UnionFind(int n = 0) {
    if (n > kCapacity) throw std::length_error("union-find: more than 64 elements");
    for (int i = 0; i < n; ++i) parent_[i] = i;
    size_ = n;
  }
  // A new element in a set of its own; returns it.
  int add() {
    if (size_ == kCapacity) throw std::length_error("union-find: more than 64 elements");
    parent_[size_] = size_;
    return size_++;
  }
  int size() const { return size_; }
  int find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  // Merges the sets of a and b; false when they were one set already.
  bool unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent_[a] = b;
    return true;
  }
  // The number of sets.
  int count() {
    int n = 0;
    for (int x = 0; x < size_; ++x) n += find(x) == x;
    return n;
  }

 private:
  std::array<int, kCapacity> parent_;
  int size_ = 0;
};

}  // namespace tptd::verify::detail
