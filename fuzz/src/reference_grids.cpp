#include "tptd/fuzz/reference_grids.h"

#include <algorithm>
#include <chrono>
#include <random>

namespace tptd::fuzz {

RandomGridsValidation validate_random_grids(long count, std::uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Dist> dists{Dist::uniform, Dist::ints, Dist::decimal, Dist::perturbed,
                                Dist::boundary};
  RandomGridsValidation v;
  v.grids = count;
  v.seed = seed;
  for (Dist d : dists) v.per_distribution.push_back({d, {}});
  std::mt19937_64 rng(seed);
  for (long gi = 0; gi < count; ++gi) {
    const std::size_t di = std::size_t(gi) % dists.size();
    cases::ReferenceTally& t = v.per_distribution[di].second;
    std::uniform_int_distribution<int> size(2, 6);
    verify::Grid g;
    g.dims = {std::size_t(size(rng)), std::size_t(size(rng)), std::size_t(size(rng))};
    const std::size_t n = g.dims[0] * g.dims[1] * g.dims[2];
    for (std::size_t s = 0; s < n; ++s)
      g.values.push_back(
          fuzz_cell(dists[di], seed, std::uint64_t(gi) * 64 + s / 8).cell.values[s % 8]);
    std::uniform_int_distribution<std::size_t> pick(0, n - 1);
    auto mid = [&]() { return (g.values[pick(rng)] + g.values[pick(rng)]) / 2; };
    cases::compare_level(g, mid(), t);
    const double a = mid(), b = mid();
    if (a != b) cases::compare_interval(g, std::min(a, b), std::max(a, b), t);
  }
  for (const auto& [d, t] : v.per_distribution) v.total.add(t);
  v.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return v;
}

}  // namespace tptd::fuzz
