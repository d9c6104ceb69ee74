#include "tptd/volume/volume_mesh.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "decompose_cells.h"
#include "grid_sweep.h"
#include "interval_cells.h"
#include "isosurface_cells.h"
#include "level_lift.h"

// The whole-volume API: each algorithm is its per-cell functor run by the grid sweep.
namespace tptd::volume {
namespace {

Parallel parallel_of(const VolumeOptions& options) {
  return Parallel{options.threads, &options.progress};
}

}  // namespace

void check_volume(const Volume& v) {
  check_grid(v);
  const std::size_t n = v.dims[0] * v.dims[1] * v.dims[2];
  if (v.values.size() != n) throw std::invalid_argument("volume: values.size() != nx*ny*nz");
  v.values.visit([](auto samples) {
    using T = typename decltype(samples)::value_type;
    if constexpr (std::is_floating_point_v<T>) {  // integer samples are finite
      for (std::size_t i = 0; i < samples.size(); ++i)
        if (!std::isfinite(samples[i]))
          throw std::invalid_argument("volume: sample " + std::to_string(i) + " is NaN or Inf");
    }
  });
}

void check_grid(const Volume& v) {
  for (int a = 0; a < 3; ++a)
    if (v.dims[a] < 2) throw std::invalid_argument("a volume needs at least 2 samples per axis");
  const std::size_t n = v.dims[0] * v.dims[1] * v.dims[2];
  if (n / v.dims[0] / v.dims[1] != v.dims[2] || n > (std::size_t(1) << 40))
    throw std::invalid_argument("volume too large");
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(v.spacing[a]) || !(v.spacing[a] > 0) || !std::isfinite(v.origin[a]))
      throw std::invalid_argument("volume: spacing must be finite and > 0, origin finite");
}

TetMesh decompose_volume(const Volume& volume, const VolumeOptions& options, double iso,
                         VolumeStats* stats) {
  check_volume(volume);
  TetMesh m;
  const auto make = [&] { return DecomposeCells(volume, options.scheme, iso); };
  for_each_cell(make, volume, MeshOutput{&m, nullptr}, stats, parallel_of(options));
  return m;
}

TetMesh interval_volume(const Volume& volume, double alpha, double beta,
                        const VolumeOptions& options, VolumeStats* stats) {
  if (std::isnan(alpha) || std::isnan(beta)) throw std::invalid_argument("alpha or beta is NaN");
  if (alpha > beta) throw std::invalid_argument("alpha > beta");
  check_volume(volume);
  TetMesh m;
  if (!(alpha < beta)) {  // a zero-thickness interval has no volume
    if (stats) *stats = VolumeStats{};
    return m;
  }
  const double magnitude = max_abs_sample(volume);
  const auto make = [&] { return IntervalCells(volume, options.scheme, alpha, beta, magnitude); };
  for_each_cell(make, volume, MeshOutput{&m, nullptr}, stats, parallel_of(options));
  return m;
}

TriMesh isosurface(const Volume& volume, double w, const VolumeOptions& options,
                   VolumeStats* stats) {
  if (!std::isfinite(w)) throw std::invalid_argument("the isovalue must be finite");
  check_volume(volume);
  TriMesh m;
  const double magnitude = max_abs_sample(volume);
  const auto make = [&] { return IsosurfaceCells(volume, options.scheme, w, magnitude); };
  for_each_cell(make, volume, MeshOutput{nullptr, &m}, stats, parallel_of(options));
  return m;
}

std::string case_code_name(int code) {
  static const char* tptd[] = {"tptd i", "tptd ii", "tptd iii", "tptd iv", "tptd v"};
  static const char* std_[] = {"std i", "std ii", "std iii", "std iv"};
  if (code == 0) return "5/6fold";
  if (code >= 1 && code <= 5) return tptd[code - 1];
  if (code >= 11 && code <= 14) return std_[code - 11];
  return "";
}

}  // namespace tptd::volume
