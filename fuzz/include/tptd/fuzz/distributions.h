#pragma once
// The fuzzer's cell distributions. Cell `index` of (seed, distribution) is drawn from
// cases::CellStream (cases/cell_stream.h) of a campaign made of seed and distribution, so it never
// depends on which other cells were drawn: shards, --start and --replay reproduce it exactly. The
// uniform cells are cases::random_cell(seed, index): those of `tptd prove --random --seed S`.
// Start here: fuzz_cell(d, seed, index).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tptd/cell.h"

namespace tptd::fuzz {

enum class Dist : unsigned char {
  uniform,  // doubles uniform in [-1, 1)
  ints,  // small integers in [-r, r], r in {1, 2, 3, 9}: ties, saddles on edges, zero discriminants
  decimal,  // one- and two-digit decimals in [-1, 1]: the near-ties of docs/verification.md F5..F9
  perturbed,  // catalogue cells (cases/) with values moved by 1..4 ulp or by a relative 1e-15..1e-3
  extreme,  // huge (2^990..2^1023, DBL_MAX), tiny (2^-1000..2^-960), subnormal and mixed magnitudes
  boundary,  // cells near the boundary between two cases: a body saddle about to cross a face, two
             // face saddle values about to cross, a face saddle about to cross an edge, a tiny xyz
             // coefficient (body saddle values about to coincide)
};

const std::vector<Dist>& all_distributions();  // in the order above
std::string_view to_string(Dist d);            // the enumerator's name: "uniform", "ints", ...
// @param[in]  name  a name to_string gives
// @param[out] out   the distribution; unchanged when false is returned
bool parse_distribution(std::string_view name, Dist& out);

struct FuzzCell {
  Cell cell;
  std::string
      variant;  // the sub-distribution, e.g. "boundary/face-cross 1e-12", "perturbed/mc33-3.2 ulp"
};

// Cell `index` of distribution `d` for `seed`.
// @param[in] d      the distribution
// @param[in] seed   the campaign
// @param[in] index  any; cells of different indices are independent draws
FuzzCell fuzz_cell(Dist d, std::uint64_t seed, std::uint64_t index);

// A 64-bit hash of (seed, d, index, salt), for seeded choices made per cell (intervals for
// STD/CTD).
// @param[in] salt  tells apart several choices made for one cell
std::uint64_t cell_key(Dist d, std::uint64_t seed, std::uint64_t index, std::uint64_t salt);

}  // namespace tptd::fuzz
