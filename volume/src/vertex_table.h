#pragma once
// The shared-vertex table of one worker: global vertex key -> local output id, open addressing.
// Keys (docs/volumes.md, "One conforming mesh"): a base vertex (a corner by its sample index, a
// face saddle tagged kFaceTag, a body saddle tagged kBodyTag) or a cut point on the segment between
// two base vertices at level 0 or 1.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace tptd::volume {

// hi = base key, lo = ~0 for a base vertex; hi = the smaller base key, lo = larger key * 2 + level
// for a cut point.
struct VertexKey {
  std::uint64_t hi = ~0ull, lo = ~0ull;
  bool operator==(const VertexKey&) const = default;
};

struct VertexKeyHash {
  std::size_t operator()(const VertexKey& k) const {
    std::uint64_t x = k.hi * 0x9E3779B97F4A7C15ull ^ (k.lo + 0x632BE59BD9B4E019ull);
    x ^= x >> 31;
    x *= 0xBF58476D1CE4E5B9ull;
    x ^= x >> 29;
    return static_cast<std::size_t>(x);
  }
};

// Base keys below kFaceTag are sample indices (corners).
inline constexpr std::uint64_t kFaceTag = 1ull << 60, kBodyTag = 2ull << 60;

// Plane flags of a vertex: on the bottom (z = k) or top (z = k + 1) plane of the current layer.
inline constexpr std::uint8_t kBottomPlane = 1, kTopPlane = 2;

using KeyedIds = std::vector<std::pair<VertexKey, std::uint32_t>>;

// Key -> (id, plane flags). Empty slots have hi == ~0 (no real key has: tags stay below 2^62).
class VertexTable {
 public:
  VertexTable() { reset(1024); }

  // The slot of `k`; `found` tells whether it holds `k` (else it is the empty slot for it).
  std::size_t find(const VertexKey& k, bool& found) const {
    std::size_t i = home(k) & mask_;
    while (true) {
      const Entry& e = entries_[i];
      if (e.key.hi == ~0ull) {
        found = false;
        return i;
      }
      if (e.key == k) {
        found = true;
        return i;
      }
      i = (i + 1) & mask_;
    }
  }
  std::uint32_t id(std::size_t slot) const { return entries_[slot].id; }

  // Stores `k` at a slot find() returned for it (not found); may rehash, invalidating slots.
  void insert(std::size_t slot, const VertexKey& k, std::uint32_t id, std::uint8_t flags) {
    entries_[slot] = Entry{k, id, flags};
    used_.push_back(static_cast<std::uint32_t>(slot));
    if (used_.size() * 2 > entries_.size()) grow();
  }

  // out = the entries with a flag in `flags` (in insertion order); then the table is emptied.
  // Visits the used slots only.
  void take(std::uint8_t flags, KeyedIds& out);
  void clear();  // empties the table (visits the used slots only)
  bool empty() const { return used_.empty(); }

 private:
  struct Entry {
    VertexKey key;
    std::uint32_t id = 0;
    std::uint8_t flags = 0;
  };
  // The first slot probed for k. Keys whose hi (a base key: a corner's sample index, a saddle's
  // tagged key) lies in one run of 8 consecutive values share a block of 64 slots at a hashed
  // place, 8 slots per hi value: the cells of a row use the same few base vertices, so their cut
  // points and saddles are found in a few cache lines instead of one random line each.
  static std::size_t home(const VertexKey& k) {
    const std::uint64_t block = VertexKeyHash{}(VertexKey{k.hi >> 3, 0});
    const std::uint64_t lo_bits = (k.lo * 0x9E3779B97F4A7C15ull) >> 61;  // 0..7
    return static_cast<std::size_t>(block << 6 | (k.hi & 7) << 3 | lo_bits);
  }
  void reset(std::size_t capacity);
  void grow();

  std::vector<Entry> entries_;
  std::vector<std::uint32_t> used_;  // the occupied slots, in insertion order
  std::size_t mask_ = 0;
};

}  // namespace tptd::volume
