#pragma once
// The random-grid part of the validation against the brute-force reference (docs/verification.md,
// "Validation against a brute-force reference"): grids of 2..6 samples per axis whose samples are
// the fuzzer's cell values (eight per cell, in order), each distribution but `extreme` in turn
// (magnitudes the reference's integer scaling cannot hold); per grid one isovalue (the midpoint of
// two random samples) and one interval, compared by cases/reference_comparison.h. Run by the
// GlobalReference tests and `tptd prove --random-grids N`.
#include <cstdint>
#include <utility>
#include <vector>

#include "tptd/cases/reference_comparison.h"
#include "tptd/fuzz/distributions.h"

namespace tptd::fuzz {

struct RandomGridsValidation {
  long grids = 0;
  std::uint64_t seed = 1;
  std::vector<std::pair<Dist, cases::ReferenceTally>> per_distribution;  // in the order run
  cases::ReferenceTally total;                                           // their sum
  double seconds = 0;
  bool passed() const { return total.disagreements == 0 && total.undecided == 0; }
};

// Grids 0..count-1 of `seed` (grid i depends on the seed and on grids 0..i-1: one random stream).
RandomGridsValidation validate_random_grids(long count, std::uint64_t seed);

}  // namespace tptd::fuzz
