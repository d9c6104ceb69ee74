#pragma once
// Internal to verify/: a small hash map from 64-bit keys to dense indices 0, 1, 2, ... in order of
// first insertion, emptied in O(1) between uses (stamped slots): the per-vertex tables of
// mesh_topology.cpp (neighbours, link edges, link triangles), which hold a few dozen keys each
// and are refilled millions of times.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tptd::verify::detail {

class DenseIndexMap {
 public:
  // Empties the map for at most max_keys distinct keys until the next reset.
  void reset(std::size_t max_keys) {
    std::size_t size = 16;
    unsigned bits = 4;
    while (size < 2 * max_keys) size *= 2, ++bits;
    if (size > slots_.size()) slots_.assign(size, Slot{});
    mask_ = size - 1;
    shift_ = 64 - bits;
    count_ = 0;
    if (++stamp_ == 0) {  // the stamps wrapped: clear them once
      for (Slot& s : slots_) s.stamp = 0;
      stamp_ = 1;
    }
  }
  // The index of key; a new key gets the next index (size() before the call), and `inserted`.
  std::uint32_t insert(std::uint64_t key, bool& inserted) {
    for (std::size_t h = (key * 0x9e3779b97f4a7c15ull) >> shift_;; h = (h + 1) & mask_) {
      Slot& s = slots_[h];
      if (s.stamp != stamp_) {
        s = {key, std::uint32_t(count_), stamp_};
        inserted = true;
        return std::uint32_t(count_++);
      }
      if (s.key == key) {
        inserted = false;
        return s.index;
      }
    }
  }
  std::size_t size() const { return count_; }

 private:
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t index = 0, stamp = 0;  // occupied in the current use when stamp == stamp_
  };
  std::vector<Slot> slots_;
  std::size_t mask_ = 0, count_ = 0;
  unsigned shift_ = 60;
  std::uint32_t stamp_ = 0;
};

}  // namespace tptd::verify::detail
