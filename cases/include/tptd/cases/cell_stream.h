#pragma once
// The seeded cell stream of every random-cell campaign: `tptd prove --random`, `tptd fuzz` (each
// distribution draws its cells from it; `uniform` is random_cell itself) and `tptd verify --fuzz`.
// Cell `index` of campaign `campaign` is drawn from a stream keyed by (campaign, index) alone, so
// it never depends on how many cells came before it: shards, --start and replays reproduce it.
// Start here: random_cell(campaign, index); CellStream for other distributions.
#include <cstdint>

#include "tptd/cell.h"

namespace tptd::cases {

// splitmix64's finaliser: the mixer behind the cell stream and every seeded search of cases/.
std::uint64_t splitmix64(std::uint64_t x);

// The draws of cell `index` of campaign `campaign`: draw n is splitmix64 applied n times to a key
// of (campaign, index).
class CellStream {
 public:
  // @param[in] campaign  the seed of the campaign
  // @param[in] index     the cell's index in it
  CellStream(std::uint64_t campaign, std::uint64_t index);
  std::uint64_t next();          // the next 64 random bits
  double unit();                 // uniform in [0, 1): 53 random bits
  double sym();                  // uniform in [-1, 1): 2 unit() - 1
  long range(long lo, long hi);  // in [lo, hi], lo <= hi (modulo bias below 2^-40 for small
                                 // ranges)
  bool coin();                   // true or false, one bit

 private:
  std::uint64_t state_;
};

// Cell `index` of campaign `campaign` (the seed): eight sym() draws, corner 0 first.
Cell random_cell(std::uint64_t campaign, std::uint64_t index);

}  // namespace tptd::cases
