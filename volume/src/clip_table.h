#pragma once
// clip_tet (interval_clip.h) by table lookup. Its pieces depend on the values only through each
// vertex's class against the interval (below alpha, at alpha, strictly between, at beta, above
// beta: every comparison clip_tet makes, f < alpha, f == beta, f_a < f_b when a level lies between
// them, ..., is decided by the two classes) and on the keys only through their order (it compares
// keys, never computes with them). So the pieces of class vector c and key order p are those of
// any representative tet with the same c and p; the table fills an entry on first use by running
// clip_tet on one and returns the same pieces, in the same order, ever after.
//
// Start here: ClipTable::pieces. One table per worker (it is filled as it is used; not shared
// between threads).
#include <array>
#include <cstdint>
#include <vector>

#include "tptd/volume/interval_clip.h"

namespace tptd::volume {

// The class of value f against [alpha, beta] (alpha < beta): 0 below, 1 at alpha, 2 strictly
// between, 3 at beta, 4 above.
inline int clip_class(double f, double alpha, double beta) {
  return int(f >= alpha) + int(f > alpha) + int(f >= beta) + int(f > beta);
}

// The pieces of one tet, packed: piece e's vertex q is ref(e, q).
struct ClipPieces {
  std::uint8_t count = 0;
  bool filled = false;
  std::uint8_t packed[kMaxClipTets][4] = {};  // i | j << 2 | level << 4 (ClipRef)
  ClipRef ref(int e, int q) const {
    const std::uint8_t b = packed[e][q];
    return ClipRef{std::uint8_t(b & 3), std::uint8_t((b >> 2) & 3), std::uint8_t(b >> 4)};
  }
};

// The 6 pairwise comparisons of 4 keys (bit 0: key0 < key1, then (0,2), (0,3), (1,2), (1,3), (2,3))
// -> their order 0..23 when the keys are distinct, else -1.
struct ClipOrderIndex {
  std::int8_t index[64];
  constexpr ClipOrderIndex() : index() {
    int next = 0;
    for (int m = 0; m < 64; ++m) {
      index[m] = -1;
      int rank[4] = {0, 0, 0, 0};
      int bit = 0;
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b, ++bit) ++rank[(m >> bit & 1) ? b : a];
      bool distinct = true;
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) distinct = distinct && rank[a] != rank[b];
      if (distinct) index[m] = std::int8_t(next++);
    }
  }
  int operator[](int m) const { return index[m]; }
};
inline constexpr ClipOrderIndex kClipOrderIndex{};

class ClipTable {
 public:
  ClipTable();

  // The pieces of clip_tet(f, key, alpha, beta), alpha < beta, where cls[q] is
  // clip_class(f[q], alpha, beta).
  const ClipPieces& pieces(const double f[4], const int cls[4], const std::uint64_t key[4],
                           double alpha, double beta) {
    const int order = kClipOrderIndex[int(key[0] < key[1]) | int(key[0] < key[2]) << 1 |
                                      int(key[0] < key[3]) << 2 | int(key[1] < key[2]) << 3 |
                                      int(key[1] < key[3]) << 4 | int(key[2] < key[3]) << 5];
    if (order < 0) return direct(f, key, alpha, beta);  // keys not distinct: not in the table
    const int index = ((cls[0] * 5 + cls[1]) * 5 + cls[2]) * 5 + cls[3];
    ClipPieces& p = entries_[std::size_t(index) * kOrders + std::size_t(order)];
    if (!p.filled) fill(p, cls, key);
    return p;
  }

 private:
  static constexpr int kOrders = 24;  // orders of 4 distinct keys

  static void pack(ClipPieces& p, const std::array<ClipRef, 4>* pieces, int count);
  void fill(ClipPieces& p, const int cls[4], const std::uint64_t key[4]);
  const ClipPieces& direct(const double f[4], const std::uint64_t key[4], double alpha,
                           double beta);

  std::vector<ClipPieces> entries_;  // 625 class vectors x 24 key orders
  ClipPieces direct_;
  std::array<ClipRef, 4> scratch_[kMaxClipTets];
};

}  // namespace tptd::volume
