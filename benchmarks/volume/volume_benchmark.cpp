// tptd_bench_volume [--quick] [--threads N] [--real-only] [--synthetic-only] [--ctd-cases]
// Reproduces the columns of the paper's Table 1: interval-volume tets and time per scheme (TPTD,
// STD, CTD, 6-fold, plus 5-fold), on the synthetic set and on the real MRI volumes when installed
// (benchmarks/install-benchmark-deps.sh). Also: TPTD with 1 and N threads, output tets per second
// per core, and peak memory per output tet (each measurement in a forked child, so that peaks do
// not mix). Prints markdown tables (docs/results.md quotes them). --ctd-cases: only the paper's
// Tables 2 and 3 (TPTD and CTD cells per case, one 1-thread run of each per data set).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "tptd/volume/synthetic.h"
#include "tptd/volume/volume_mesh.h"

#if __has_include("tptd/io/read_volume.h")
#include "tptd/io/read_volume.h"
#define TPTD_HAVE_IO 1
#else
#define TPTD_HAVE_IO 0
#endif

namespace {

using namespace tptd;

struct Dataset {
  std::string name;
  std::function<Volume()> load;
  double alpha, beta;
};

struct Result {
  double seconds = 0, cpu_seconds = 0;
  std::uint64_t tets = 0, vertices = 0, cells_met = 0, fallbacks = 0, pyramid_fixes = 0,
                std_unmatched = 0, no_surface = 0, forced_apex = 0;
  double rss_before_kb = 0, rss_peak_kb = 0;
  std::uint64_t per_case[volume::kCaseCodes] = {};
};

double cpu_now() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss);
}

// Runs `repeat` times in a forked child; reports the best wall time and the child's peak RSS.
Result measure(const Dataset& d, Scheme scheme, unsigned threads, int repeat) {
  int fd[2];
  if (pipe(fd) != 0) std::abort();
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    Result r;
    const Volume v = d.load();
    r.rss_before_kb = rss_kb();
    r.seconds = INFINITY;
    for (int i = 0; i < repeat; ++i) {
      volume::VolumeOptions o;
      o.scheme = scheme;
      o.threads = threads;
      volume::VolumeStats s;
      const double c0 = cpu_now();
      const auto t0 = std::chrono::steady_clock::now();
      TetMesh m = volume::interval_volume(v, d.alpha, d.beta, o, &s);
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double c = cpu_now() - c0;
      if (t < r.seconds) {
        r.seconds = t;
        r.cpu_seconds = c;
      }
      r.tets = s.tets;
      r.vertices = s.vertices;
      r.cells_met = s.cells_met;
      r.fallbacks = s.tptd_fallbacks;
      r.pyramid_fixes = s.pyramid_fixes;
      r.std_unmatched = s.std_unmatched;
      r.no_surface = s.cells_no_surface;
      r.forced_apex = s.std_forced_apex;
      for (int k = 0; k < volume::kCaseCodes; ++k) r.per_case[k] = s.cells_per_case[k];
      if (i == 0) r.rss_peak_kb = rss_kb();  // the first run's peak: one mesh alive
    }
    if (write(fd[1], &r, sizeof r) != ssize_t(sizeof r)) _exit(1);
    _exit(0);
  }
  close(fd[1]);
  Result r;
  if (read(fd[0], &r, sizeof r) != ssize_t(sizeof r)) std::fprintf(stderr, "child failed\n");
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return r;
}

std::string fmt_bound(double x) {
  if (std::isinf(x)) return x < 0 ? "-inf" : "inf";
  char b[32];
  std::snprintf(b, sizeof b, "%g", x);
  return b;
}

bool exists(const char* path) {
  return access(path, R_OK) == 0;
}

// The paper's Table 2: TPTD cells per case among the cells that meet the interval volume.
void print_table2(const std::vector<Dataset>& sets, const std::vector<Result>& tptd) {
  std::printf("\n## TPTD: cells per case (cells that meet the interval volume)\n\n");
  std::printf("| data | i | ii | iii | iv | v | total |\n|---|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const Result& r = tptd[i];
    std::printf("| %s |", sets[i].name.c_str());
    for (int c = 1; c <= 5; ++c)
      std::printf(" %llu (%.1f%%) |", static_cast<unsigned long long>(r.per_case[c]),
                  r.cells_met ? 100.0 * double(r.per_case[c]) / double(r.cells_met) : 0.0);
    std::printf(" %llu |\n", static_cast<unsigned long long>(r.cells_met));
    std::fflush(stdout);
  }
}

// The paper's Table 3: CTD cells per case among the cells that meet the interval volume. A CTD cell
// holding both boundary isosurfaces is TPTD (codes 1..5), one is STD at that isovalue (11..14),
// none is the 6-fold (STD code i, counted apart too; the paper counts it as case (i), "perform
// 6-fold").
void print_table3(const std::vector<Dataset>& sets, const std::vector<Result>& ctd) {
  std::printf(
      "\n## CTD: cells per case (cells that meet the interval volume; the paper's Table 3)\n\n");
  std::printf(
      "| data | alpha, beta | STD (i) | STD (ii) | STD (iii) | STD (iv) | TPTD (both surfaces) | "
      "total | "
      "STD (i) with no boundary surface (6-fold) | TPTD cells by case i / ii / iii / iv / v | "
      "pyramid fixes | STD cells built from a forced face's saddle | STD unmatched |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const Result& r = ctd[i];
    auto pc = [&](std::uint64_t n) {
      char b[64];
      std::snprintf(b, sizeof b, "%llu (%.1f%%)", static_cast<unsigned long long>(n),
                    r.cells_met ? 100.0 * double(n) / double(r.cells_met) : 0.0);
      return std::string(b);
    };
    std::uint64_t tptd = 0;
    for (int c = 1; c <= 5; ++c) tptd += r.per_case[c];
    // The paper's CTD columns: case (i) = STD (i), which includes the 6-fold cells holding no
    // boundary surface; TPTD cells (both surfaces) in their own column.
    auto u = [](std::uint64_t n) { return static_cast<unsigned long long>(n); };
    std::printf(
        "| %s | %s, %s | %s | %s | %s | %s | %s | %llu | %llu | %llu / %llu / %llu / %llu / %llu | "
        "%llu | %llu | %llu |\n",
        sets[i].name.c_str(), fmt_bound(sets[i].alpha).c_str(), fmt_bound(sets[i].beta).c_str(),
        pc(r.per_case[11]).c_str(), pc(r.per_case[12]).c_str(), pc(r.per_case[13]).c_str(),
        pc(r.per_case[14]).c_str(), pc(tptd).c_str(), u(r.cells_met), u(r.no_surface),
        u(r.per_case[1]), u(r.per_case[2]), u(r.per_case[3]), u(r.per_case[4]), u(r.per_case[5]),
        u(r.pyramid_fixes), u(r.forced_apex), u(r.std_unmatched));
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, real = true, synth = true, ctd_only = false;
  unsigned threads = 2;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[i], "--real-only"))
      synth = false;
    else if (!std::strcmp(argv[i], "--synthetic-only"))
      real = false;
    else if (!std::strcmp(argv[i], "--ctd-cases"))
      ctd_only = true;
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
      threads = unsigned(std::atoi(argv[++i]));
  }
  std::vector<Dataset> sets;
  if (synth) {
    const std::size_t n = quick ? 32 : 64;
    auto syn = [&](const char* name, std::size_t size, double a, double b) {
      sets.push_back({std::string(name) + " " + std::to_string(size) + "^3",
                      [=] { return volume::make_synthetic(name, size); }, a, b});
    };
    syn("dumbbell", n, -0.15, -0.01);
    syn("dumbbell", n, -0.04, -0.01);  // thin
    syn("sphere", n, -INFINITY, 0.0);
    syn("marschner-lobb", n, 0.45, 0.55);
    syn("tangle", n, -0.5, 0.5);
    syn("random", quick ? 24 : 48, 0.45, 0.55);
    if (!quick) syn("marschner-lobb", 160, 0.3, 0.7);
  }
#if TPTD_HAVE_IO
  if (real) {
    const char* ch2 = "/usr/share/mricron/templates/ch2.nii.gz";
    const char* ch2b = "/usr/share/mricron/templates/ch2better.nii.gz";
    const char* brain = "/usr/share/doc/tachyon/examples/scenes/vol/brain.256x256x109";
    if (exists(ch2)) {
      sets.push_back(
          {"ch2 181x217x181 (MRI)", [=] { return io::read_volume(ch2); }, 80.1, INFINITY});
      sets.push_back({"ch2 thin (MRI)", [=] { return io::read_volume(ch2); }, 80.1, 89.5});
    }
    if (exists(ch2b) && !quick)
      sets.push_back(
          {"ch2better 301x370x316 (MRI)", [=] { return io::read_volume(ch2b); }, 80.1, INFINITY});
    if (exists(brain)) {
      sets.push_back({"brain 256x256x109 (MR, raw)",
                      [=] {
                        io::RawOptions o;
                        o.dims = {256, 256, 109};
                        o.type = io::SampleType::uint8;
                        return io::read_raw(brain, o);
                      },
                      80.1, INFINITY});
    }
  }
#else
  (void)real;
  (void)exists;
#endif
  if (ctd_only) {
    std::vector<Result> tptd, ctd;
    for (const auto& d : sets) {
      tptd.push_back(measure(d, Scheme::tptd, 1, 1));
      ctd.push_back(measure(d, Scheme::ctd, 1, 1));
    }
    print_table2(sets, tptd);
    print_table3(sets, ctd);
    return 0;
  }
  const int repeat = quick ? 1 : 3;
  const Scheme schemes[] = {Scheme::tptd, Scheme::std_single, Scheme::ctd, Scheme::six_fold,
                            Scheme::five_fold};
  std::printf(
      "## Table 1: interval volume tets (wall ms / CPU ms of the fastest of %d runs, 1 "
      "thread)\n\n",
      repeat);
  std::printf(
      "| data | alpha, beta | TPTD | STD | CTD | 6-fold | 5-fold | TPTD/6-fold (wall, CPU) |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  std::vector<Result> tptd1(sets.size()), ctd1(sets.size());
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const auto& d = sets[i];
    std::printf("| %s | %s, %s |", d.name.c_str(), fmt_bound(d.alpha).c_str(),
                fmt_bound(d.beta).c_str());
    double t_tptd = 0, t_six = 0, c_tptd = 0, c_six = 0;
    for (Scheme s : schemes) {
      const Result r = measure(d, s, 1, repeat);
      if (s == Scheme::tptd) t_tptd = r.seconds, c_tptd = r.cpu_seconds, tptd1[i] = r;
      if (s == Scheme::six_fold) t_six = r.seconds, c_six = r.cpu_seconds;
      if (s == Scheme::ctd) ctd1[i] = r;
      std::printf(" %llu (%.0f / %.0f)%s |", static_cast<unsigned long long>(r.tets),
                  r.seconds * 1e3, r.cpu_seconds * 1e3, r.fallbacks ? "*" : "");
      std::fflush(stdout);
    }
    std::printf(" %.2fx, %.2fx |\n", t_tptd / t_six, c_tptd / c_six);
  }
  print_table2(sets, tptd1);
  print_table3(sets, ctd1);
  std::printf("\n## TPTD throughput, threads and memory\n\n");
  std::printf(
      "| data | tets | 1 thread wall (CPU) | %u threads wall (CPU) | speed-up (wall) | "
      "M tets/s per CPU-second (1 thread) | peak bytes/tet (whole process) | bytes/tet "
      "above the input |\n",
      threads);
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const Result& r1 = tptd1[i];
    const Result rn = measure(sets[i], Scheme::tptd, threads, repeat);
    std::printf("| %s | %llu | %.0f ms (%.0f) | %.0f ms (%.0f) | %.2fx | %.2f | %.1f | %.1f |\n",
                sets[i].name.c_str(), static_cast<unsigned long long>(r1.tets), r1.seconds * 1e3,
                r1.cpu_seconds * 1e3, rn.seconds * 1e3, rn.cpu_seconds * 1e3,
                r1.seconds / rn.seconds, double(r1.tets) / r1.cpu_seconds / 1e6,
                r1.rss_peak_kb * 1024 / double(r1.tets),
                (r1.rss_peak_kb - r1.rss_before_kb) * 1024 / double(r1.tets));
    std::fflush(stdout);
  }
  std::printf(
      "\n(* a scheme column marked * had cells where TPTD threw and the centre fallback "
      "was used.)\n");
  return 0;
}
