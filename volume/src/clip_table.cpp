#include "clip_table.h"

namespace tptd::volume {

ClipTable::ClipTable() : entries_(625 * kOrders) {}

void ClipTable::pack(ClipPieces& p, const std::array<ClipRef, 4>* pieces, int count) {
  p.count = std::uint8_t(count);
  for (int e = 0; e < count; ++e)
    for (int q = 0; q < 4; ++q) {
      const ClipRef& r = pieces[e][q];
      p.packed[e][q] = std::uint8_t(r.i | r.j << 2 | r.level << 4);
    }
  p.filled = true;
}

void ClipTable::fill(ClipPieces& p, const int cls[4], const std::uint64_t key[4]) {
  // A representative tet on [0, 1]: one value per class, and the keys' ranks as keys.
  static constexpr double kValue[5] = {-1, 0, 0.5, 1, 2};
  double f[4];
  std::uint64_t rank[4];
  for (int q = 0; q < 4; ++q) {
    f[q] = kValue[cls[q]];
    rank[q] = 0;
    for (int r = 0; r < 4; ++r) rank[q] += key[r] < key[q];
  }
  pack(p, scratch_, clip_tet(f, rank, 0.0, 1.0, scratch_));
}

const ClipPieces& ClipTable::direct(const double f[4], const std::uint64_t key[4], double alpha,
                                    double beta) {
  pack(direct_, scratch_, clip_tet(f, key, alpha, beta, scratch_));
  return direct_;
}

}  // namespace tptd::volume
