#pragma once
// Internal to verify/: a union-find that several threads may unite in at once (the vertex
// components of a mesh, mesh_topology.cpp). A root is linked under the smaller root only, with one
// compare-and-swap, so no cycle can form and the sets after all unions do not depend on their
// order; finds halve paths (a parent only ever moves to one of its ancestors, so a stale read is
// still an ancestor). Read the sets (find, roots) after the uniting threads were joined.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

namespace tptd::verify::detail {

class ConcurrentUnionFind {
 public:
  // Elements 0 .. n-1, each in a set of its own.
  explicit ConcurrentUnionFind(std::size_t n)
      : parent_(new std::atomic<std::uint32_t>[checked(n)]) {
    for (std::size_t i = 0; i < n; ++i) parent_[i].store(std::uint32_t(i), kRelaxed);
  }
  std::uint32_t find(std::uint32_t x) {
    for (;;) {
      std::uint32_t p = parent_[x].load(kRelaxed);
      if (p == x) return x;
      const std::uint32_t g = parent_[p].load(kRelaxed);
      if (g != p) parent_[x].compare_exchange_weak(p, g, kRelaxed);
      x = g;
    }
  }
  // Merges the sets of a and b.
  void unite(std::uint32_t a, std::uint32_t b) {
    for (;;) {
      a = find(a);
      b = find(b);
      if (a == b) return;
      if (a < b) std::swap(a, b);  // link the larger root under the smaller
      std::uint32_t expected = a;
      if (parent_[a].compare_exchange_strong(expected, b, std::memory_order_acq_rel)) return;
    }
  }

 private:
  static std::size_t checked(std::size_t n) {
    if (n > std::numeric_limits<std::uint32_t>::max())
      throw std::length_error("union-find: more than 2^32 - 1 elements");
    return n;
  }
  static constexpr std::memory_order kRelaxed = std::memory_order_relaxed;
  std::unique_ptr<std::atomic<std::uint32_t>[]> parent_;
};

}  // namespace tptd::verify::detail
