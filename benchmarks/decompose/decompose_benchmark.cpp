// Single-cell decomposition per scheme (Google Benchmark). Cells: seeded uniform random values in
// [-1, 1] (BM_*/random: 4096 cells, so every TPTD case occurs as often as in uniform random cells),
// and for TPTD cells drawn per case so that every case's cost shows. Run:
//   build/benchmarks/decompose/tptd_bench_decompose
// TPTD / 6-fold on random cells: BM_AllRandomCells/tptd against BM_AllRandomCells/6fold of the
// same run (each iteration decomposes all 4096 random cells once, so the cases are weighted exactly
// as they occur in that set; "time/cell" is the CPU time per cell in seconds).
//
// TPTD / 6-fold on the cells of a real volume: BM_Ch2Cells/tptd against BM_Ch2Cells/6fold, the
// cells of ch2 (mricron-data) that meet [80.1, inf), every k-th of them (65,536 in all, so the
// cases are weighted as they occur in ch2), TPTD as the volume sweep runs it (the exact
// saddle-free test, then the saddles and the case only where it fails).
//
// Each decomposition runs in a noinline function (*_one below), so that callgrind can count the
// instructions of exactly the decompositions (benchmarks/decompose/callgrind_profile.sh):
//   valgrind --tool=callgrind --toggle-collect='*tptd_one*' build/benchmarks/decompose/
//     tptd_bench_decompose --benchmark_filter='BM_AllRandomCells/tptd' --benchmark_min_time=0.01
// (Ir per cell = the collected Ir / (4096 x the iterations printed)).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/stat.h>

#include "tptd/five_fold.h"
#include "tptd/io/read_volume.h"
#include "tptd/saddles.h"
#include "tptd/six_fold.h"
#include "tptd/std_single.h"
#include "tptd/tptd.h"

namespace {

using namespace tptd;

constexpr std::size_t kRandomCells = 4096;

// Uniform random cells; with want_case, only cells of that TPTD case (1..5).
std::vector<Cell> random_cells(std::size_t n, int want_case = 0) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Cell> cells;
  for (std::size_t tries = 0; cells.size() < n && tries < n * 20000; ++tries) {
    Cell c;
    for (double& v : c.values) v = u(rng);
    if (want_case) {
      const CellSaddles s = cell_saddles(c);
      if (int(classify_tptd(s.face_count, s.body.count)) != want_case) continue;
    }
    cells.push_back(c);
  }
  return cells;
}

[[gnu::noinline]] void five_fold_one(const Cell& c, int parity, Decomposition& d) {
  decompose_five_fold(c, parity, d);
}
[[gnu::noinline]] void six_fold_one(const Cell& c, Decomposition& d) {
  decompose_six_fold(c, d);
}
[[gnu::noinline]] void saddles_one(const Cell& c, CellSaddles& s) {
  s = cell_saddles(c);
}
// The whole TPTD decomposition of a cell as the volume sweep runs it: saddles, then the case.
[[gnu::noinline]] void tptd_one(const Cell& c, Decomposition& d) {
  try {
    decompose_tptd(c, cell_saddles(c), d);
  } catch (const ImpossibleCaseError&) {
  }
}
[[gnu::noinline]] void std_one(const Cell& c, Decomposition& d) {
  decompose_std(c, cell_saddles(c), 0.0, d);
}

void BM_FiveFold(benchmark::State& st) {
  const auto cells = random_cells(kRandomCells);
  Decomposition d;
  std::size_t i = 0;
  for (auto _ : st) {
    five_fold_one(cells[i % kRandomCells], int(i & 1), d);
    ++i;
    benchmark::DoNotOptimize(d.tets.data());
  }
}
BENCHMARK(BM_FiveFold);

void BM_SixFold(benchmark::State& st) {
  const auto cells = random_cells(kRandomCells);
  Decomposition d;
  std::size_t i = 0;
  for (auto _ : st) {
    six_fold_one(cells[i++ % kRandomCells], d);
    benchmark::DoNotOptimize(d.tets.data());
  }
}
BENCHMARK(BM_SixFold);

void BM_Saddles(benchmark::State& st) {
  const auto cells = random_cells(kRandomCells);
  CellSaddles s;
  std::size_t i = 0;
  for (auto _ : st) {
    saddles_one(cells[i++ % kRandomCells], s);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_Saddles);

// Arg: 0 random cells (any case), 1..5 cells of that TPTD case. Includes cell_saddles.
void BM_Tptd(benchmark::State& st) {
  const auto cells = random_cells(st.range(0) == 0 ? kRandomCells : 256, int(st.range(0)));
  if (cells.empty()) {
    st.SkipWithError("no cells of this case");
    return;
  }
  Decomposition d;
  std::size_t i = 0, tets = 0;
  for (auto _ : st) {
    tptd_one(cells[i++ % cells.size()], d);
    tets += d.tets.size();
    benchmark::DoNotOptimize(d.tets.data());
  }
  st.counters["tets/cell"] = benchmark::Counter(double(tets) / double(st.iterations()));
}
BENCHMARK(BM_Tptd)->DenseRange(0, 5);

// STD at w = 0 on random cells (includes cell_saddles and, where needed, the TPTD comparison).
void BM_Std(benchmark::State& st) {
  const auto cells = random_cells(kRandomCells);
  Decomposition d;
  std::size_t i = 0, tets = 0;
  for (auto _ : st) {
    std_one(cells[i++ % kRandomCells], d);
    tets += d.tets.size();
    benchmark::DoNotOptimize(d.tets.data());
  }
  st.counters["tets/cell"] = benchmark::Counter(double(tets) / double(st.iterations()));
}
BENCHMARK(BM_Std);

// Every cell of `cells` decomposed by `one` once per iteration; "time/cell" is the CPU time per
// cell.
void decompose_every_cell(benchmark::State& st, const std::vector<Cell>& cells,
                          void (*one)(const Cell&, Decomposition&)) {
  Decomposition d;
  for (auto _ : st) {
    for (const Cell& c : cells) {
      one(c, d);
      benchmark::DoNotOptimize(d.tets.data());
    }
  }
  st.counters["time/cell"] =
      benchmark::Counter(double(st.iterations()) * double(cells.size()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Every random cell once per iteration: arg 0 the 6-fold, 1 TPTD (with cell_saddles).
void BM_AllRandomCells(benchmark::State& st) {
  decompose_every_cell(st, random_cells(kRandomCells), st.range(0) == 1 ? tptd_one : six_fold_one);
}
BENCHMARK(BM_AllRandomCells)->ArgName("tptd")->Arg(0)->Arg(1);

// The 256 cells of one TPTD case (1..5), each once per iteration: every cell of the set weighs
// the same, so per-case Ir per cell (callgrind_profile.sh) does not depend on the iteration count.
void BM_AllCaseCells(benchmark::State& st) {
  decompose_every_cell(st, random_cells(256, int(st.range(0))), tptd_one);
}
BENCHMARK(BM_AllCaseCells)->ArgName("case")->DenseRange(1, 5);

// Every k-th cell of ch2 that meets [80.1, inf) (its largest corner >= 80.1), 65,536 cells; empty
// when mricron-data is not installed.
std::vector<Cell> ch2_cells() {
  const std::string path = "/usr/share/mricron/templates/ch2.nii.gz";
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return {};
  const Volume v = io::read_volume(path);
  std::vector<Cell> met;
  for (std::size_t k = 0; k + 1 < v.dims[2]; ++k)
    for (std::size_t j = 0; j + 1 < v.dims[1]; ++j)
      for (std::size_t i = 0; i + 1 < v.dims[0]; ++i) {
        Cell c;
        double max = -INFINITY;
        for (int q = 0; q < 8; ++q) {
          c.values[q] = v.at(i + (q & 1), j + ((q >> 1) & 1), k + ((q >> 2) & 1));
          max = std::max(max, c.values[q]);
        }
        if (max >= 80.1) met.push_back(c);
      }
  const std::size_t want = 65536, stride = std::max<std::size_t>(1, met.size() / want);
  std::vector<Cell> cells;
  for (std::size_t n = 0; n < met.size() && cells.size() < want; n += stride)
    cells.push_back(met[n]);
  return cells;
}

[[gnu::noinline]] void tptd_as_sweep_one(const Cell& c, Decomposition& d) {
  if (cell_has_no_saddles(c)) {
    decompose_six_fold(c, d);
    return;
  }
  tptd_one(c, d);
}

// Arg 0: the 6-fold; 1: TPTD as the sweep runs it. Every sampled cell of ch2 once per iteration.
void BM_Ch2Cells(benchmark::State& st) {
  static const std::vector<Cell> cells = ch2_cells();
  if (cells.empty()) {
    st.SkipWithError("ch2.nii.gz (mricron-data) is not installed");
    return;
  }
  decompose_every_cell(st, cells, st.range(0) == 1 ? tptd_as_sweep_one : six_fold_one);
}
BENCHMARK(BM_Ch2Cells)->ArgName("tptd")->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
