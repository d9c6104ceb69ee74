// Global topology vs isosurface extraction on the same 256 x 256 x 100 smooth field at w = 0.3:
//   build/benchmarks/global/tptd_bench_global
// The ratio global / isosurface is the figure docs/verification.md quotes (issue target: <= 2).
#include <benchmark/benchmark.h>

#include <cmath>

#include "tptd/verify/global_topology.h"
#include "tptd/volume.h"
#include "tptd/volume/volume_mesh.h"

namespace {

constexpr std::size_t kNx = 256, kNy = 256, kNz = 100;

double smooth_field(std::size_t i, std::size_t j, std::size_t k) {
  const double x = double(i) / 9.3, y = double(j) / 7.1, z = double(k) / 5.7;
  return std::sin(x) * std::cos(y) + std::sin(y + 0.3) * std::cos(z) +
         std::sin(z + 0.7) * std::cos(x) + 0.2 * std::sin(3.1 * x + 2.3 * y - 1.7 * z);
}

const tptd::Volume& volume() {
  static const tptd::Volume v = [] {
    tptd::Volume out;
    out.dims = {kNx, kNy, kNz};
    out.values.reserve(kNx * kNy * kNz);
    for (std::size_t k = 0; k < kNz; ++k)
      for (std::size_t j = 0; j < kNy; ++j)
        for (std::size_t i = 0; i < kNx; ++i) out.values.push_back(smooth_field(i, j, k));
    return out;
  }();
  return v;
}

void BM_GlobalTopology(benchmark::State& state) {
  tptd::verify::Grid g;
  g.dims = volume().dims;
  g.values = volume().values;
  const auto w = tptd::verify::parse_rational("0.3");
  for (auto _ : state) {
    const auto t = tptd::verify::global_topology(g, w);
    benchmark::DoNotOptimize(t.plus.b0);
  }
}

void BM_Isosurface(benchmark::State& state) {
  tptd::volume::VolumeOptions o;
  o.threads = 1;
  for (auto _ : state) {
    const auto m = tptd::volume::isosurface(volume(), 0.3, o);
    benchmark::DoNotOptimize(m.triangles.size());
  }
}

BENCHMARK(BM_Isosurface)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_GlobalTopology)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
