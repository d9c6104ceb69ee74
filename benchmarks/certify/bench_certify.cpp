// bench_certify: full TPTD certificates (decomposition by core, exact analysis, validity, PL and
// trilinear topology on every interval) per second on seeded uniform random cells.
//   BM_Certify/filtered          interval filter in front of the exact path (the default)
//   BM_Certify/exact_only        exact arithmetic only (Gmpq and Q(sqrt(D)))
//   BM_Certify/filtered_with_mc33 also method C on every interval (the cross-check)
//   BM_Analysis/*                the exact analysis alone
// items_per_second = certificates per second (one core).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "tptd/verify/certificate.h"

namespace {

using namespace tptd;
using namespace tptd::verify;

const std::vector<Cell>& cells() {
  static const std::vector<Cell> c = [] {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    std::vector<Cell> v(4096);
    for (auto& cell : v)
      for (double& x : cell.values) x = d(rng);
    return v;
  }();
  return c;
}

void run(benchmark::State& state, bool exact, bool mc33) {
  CertifyOptions o;
  o.force_exact = exact;
  o.method_c = mc33;
  const auto& cs = cells();
  size_t i = 0;
  long certified = 0;
  for (auto _ : state) {
    const auto c = certify(cs[i++ % cs.size()], Scheme::tptd, o);
    certified += c.certified();
    benchmark::DoNotOptimize(c.rows.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["certified_fraction"] = double(certified) / double(state.iterations());
}

void BM_Certify_filtered(benchmark::State& s) {
  run(s, false, false);
}
void BM_Certify_exact_only(benchmark::State& s) {
  run(s, true, false);
}
void BM_Certify_filtered_with_mc33(benchmark::State& s) {
  run(s, false, true);
}
void BM_Certify_exact_only_with_mc33(benchmark::State& s) {
  run(s, true, true);
}

void BM_Analysis(benchmark::State& state, bool exact) {
  AnalysisOptions o;
  o.force_exact = exact;
  const auto& cs = cells();
  size_t i = 0;
  for (auto _ : state) {
    const auto a = analyze_exact(cs[i++ % cs.size()], nullptr, o);
    benchmark::DoNotOptimize(a.level_count);
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_Analysis_filtered(benchmark::State& s) {
  BM_Analysis(s, false);
}
void BM_Analysis_exact_only(benchmark::State& s) {
  BM_Analysis(s, true);
}

BENCHMARK(BM_Certify_filtered);
BENCHMARK(BM_Certify_exact_only);
BENCHMARK(BM_Certify_filtered_with_mc33);
BENCHMARK(BM_Certify_exact_only_with_mc33);
BENCHMARK(BM_Analysis_filtered);
BENCHMARK(BM_Analysis_exact_only);

}  // namespace

BENCHMARK_MAIN();
