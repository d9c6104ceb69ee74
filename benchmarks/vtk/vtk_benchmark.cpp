// tptd_bench_vtk [--threads N]: the same interval volume by VTK and by tptd, in one process.
//   VTK A: vtkTableBasedClipDataSet (>= alpha) -> vtkTableBasedClipDataSet (<= beta)
//          -> vtkDataSetTriangleFilter (tetrahedra only)
//   VTK B: vtkClipVolume (>= alpha, Mixed3DCellGenerationOff) -> vtkClipDataSet (<= beta)
//          -> vtkDataSetTriangleFilter (tetrahedra only)
//   tptd:  interval_volume with TPTD and with 6-fold, 1 and N threads
// Times are the best of 3 wall-clock runs. Prints a markdown table.
#include <vtkClipDataSet.h>
#include <vtkClipVolume.h>
#include <vtkDataSetTriangleFilter.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkMultiThreader.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>
#include <vtkTableBasedClipDataSet.h>
#include <vtkUnstructuredGrid.h>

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
#include <unistd.h>

namespace {

using Clock = std::chrono::steady_clock;

double best_of(int n, const std::function<void()>& f) {
  double best = INFINITY;
  for (int i = 0; i < n; ++i) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return best;
}

vtkSmartPointer<vtkImageData> to_vtk(const tptd::Volume& v) {
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(int(v.dims[0]), int(v.dims[1]), int(v.dims[2]));
  img->SetSpacing(v.spacing[0], v.spacing[1], v.spacing[2]);
  img->SetOrigin(v.origin[0], v.origin[1], v.origin[2]);
  vtkNew<vtkDoubleArray> a;
  a->SetName("value");
  a->SetNumberOfTuples(vtkIdType(v.values.size()));
  for (std::size_t i = 0; i < v.values.size(); ++i) a->SetValue(vtkIdType(i), v.values[i]);
  img->GetPointData()->SetScalars(a);
  return img;
}

vtkIdType count_tets(vtkUnstructuredGrid* g) {
  vtkIdType n = 0;
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) n += g->GetCellType(c) == VTK_TETRA;
  return n;
}

struct Set {
  std::string name;
  std::function<tptd::Volume()> load;
  double alpha, beta;
};

}  // namespace

int main(int argc, char** argv) {
  unsigned threads = 2;
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "--threads")) threads = unsigned(std::atoi(argv[i + 1]));
  vtkSMPTools::Initialize(int(threads));
  std::vector<Set> sets = {
      {"marschner-lobb 64^3", [] { return tptd::volume::make_synthetic("marschner-lobb", 64); },
       0.45, 0.55},
      {"tangle 64^3", [] { return tptd::volume::make_synthetic("tangle", 64); }, -0.5, 0.5},
      {"dumbbell 64^3", [] { return tptd::volume::make_synthetic("dumbbell", 64); }, -0.15, -0.01},
  };
#if TPTD_HAVE_IO
  const char* ch2 = "/usr/share/mricron/templates/ch2.nii.gz";
  if (access(ch2, R_OK) == 0) {
    sets.push_back({"ch2 64^3 crop (MRI)",
                    [=] {
                      const tptd::Volume full = tptd::io::read_volume(ch2);
                      tptd::Volume v;
                      v.dims = {64, 64, 64};
                      v.spacing = full.spacing;
                      v.origin = full.origin;
                      v.values.resize(64 * 64 * 64);
                      const std::size_t o[3] = {(full.dims[0] - 64) / 2, (full.dims[1] - 64) / 2,
                                                (full.dims[2] - 64) / 2};
                      for (std::size_t k = 0; k < 64; ++k)
                        for (std::size_t j = 0; j < 64; ++j)
                          for (std::size_t i = 0; i < 64; ++i)
                            v.values.doubles()[i + 64 * (j + 64 * k)] =
                                full.at(o[0] + i, o[1] + j, o[2] + k);
                      return v;
                    },
                    80.1, INFINITY});
    sets.push_back(
        {"ch2 181x217x181 (MRI)", [=] { return tptd::io::read_volume(ch2); }, 80.1, INFINITY});
  }
#endif
  std::printf("VTK SMP backend: %s, %d threads\n\n", vtkSMPTools::GetBackend(),
              vtkSMPTools::GetEstimatedNumberOfThreads());
  std::printf(
      "| data | alpha, beta | VTK A tets | VTK A time | VTK B tets | VTK B time | tptd TPTD "
      "tets | TPTD 1 thread | TPTD %u threads | 6-fold tets | 6-fold %u threads | TPTD "
      "speed-up vs best VTK (M tets/s ratio) |\n",
      threads, threads);
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& s : sets) {
    const tptd::Volume v = s.load();
    auto img = to_vtk(v);
    const double hi = std::isinf(s.beta) ? 1e300 : s.beta;
    vtkIdType tets_a = 0, tets_b = 0;
    const double t_a = best_of(3, [&] {
      vtkNew<vtkTableBasedClipDataSet> lo;
      lo->SetInputData(img);
      lo->SetValue(s.alpha);
      lo->InsideOutOff();
      vtkNew<vtkTableBasedClipDataSet> up;
      up->SetInputConnection(lo->GetOutputPort());
      up->SetValue(hi);
      up->InsideOutOn();
      vtkNew<vtkDataSetTriangleFilter> tri;
      tri->SetInputConnection(up->GetOutputPort());
      tri->TetrahedraOnlyOn();
      tri->Update();
      tets_a = count_tets(tri->GetOutput());
    });
    const double t_b = best_of(3, [&] {
      vtkNew<vtkClipVolume> lo;
      lo->SetInputData(img);
      lo->SetValue(s.alpha);
      lo->Mixed3DCellGenerationOff();
      vtkNew<vtkClipDataSet> up;
      up->SetInputConnection(lo->GetOutputPort());
      up->SetValue(hi);
      up->InsideOutOn();
      vtkNew<vtkDataSetTriangleFilter> tri;
      tri->SetInputConnection(up->GetOutputPort());
      tri->TetrahedraOnlyOn();
      tri->Update();
      tets_b = count_tets(tri->GetOutput());
    });
    std::uint64_t tets_t = 0, tets_6 = 0;
    auto ours = [&](tptd::Scheme sc, unsigned th, std::uint64_t& tets) {
      return best_of(3, [&] {
        tptd::volume::VolumeOptions o;
        o.scheme = sc;
        o.threads = th;
        tets = tptd::volume::interval_volume(v, s.alpha, s.beta, o).tets.size();
      });
    };
    const double t_t1 = ours(tptd::Scheme::tptd, 1, tets_t);
    const double t_tn = ours(tptd::Scheme::tptd, threads, tets_t);
    const double t_6n = ours(tptd::Scheme::six_fold, threads, tets_6);
    const double vtk_rate = std::max(double(tets_a) / t_a, double(tets_b) / t_b);
    std::printf(
        "| %s | %g, %g | %lld | %.0f ms (%.2f M/s) | %lld | %.0f ms (%.2f M/s) | %llu | "
        "%.0f ms | %.0f ms (%.2f M/s) | %llu | %.0f ms | %.1fx |\n",
        s.name.c_str(), s.alpha, s.beta, static_cast<long long>(tets_a), t_a * 1e3,
        double(tets_a) / t_a / 1e6, static_cast<long long>(tets_b), t_b * 1e3,
        double(tets_b) / t_b / 1e6, static_cast<unsigned long long>(tets_t), t_t1 * 1e3, t_tn * 1e3,
        double(tets_t) / t_tn / 1e6, static_cast<unsigned long long>(tets_6), t_6n * 1e3,
        (double(tets_t) / t_tn) / vtk_rate);
    std::fflush(stdout);
  }
  return 0;
}
