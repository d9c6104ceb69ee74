#pragma once
// The cells of a volume's sample grid: cell (i, j, k) spans samples (i..i+1, j..j+1, k..k+1); its
// corner q = x + 2y + 4z is sample (i + x, j + y, k + z).
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "tptd/cell.h"
#include "tptd/volume.h"

namespace tptd::volume {

// The samples a sweep reads: values[s - first_sample] is sample s (its global index). The whole
// volume's values, or a slab of z layers when streaming (stream_mesh.h).
struct SampleWindow {
  const double* values = nullptr;
  std::size_t first_sample = 0;
};

struct GridCell {
  std::size_t index[3] = {0, 0, 0};  // (i, j, k)
  Cell cell;                         // the 8 corner values
  double min = INFINITY, max = -INFINITY;
};

class GridCells {
 public:
  // `volume` gives the grid (dims, spacing, origin); the samples come from `window`, or from
  // volume.values when window.values is null.
  explicit GridCells(const Volume& volume, SampleWindow window = {})
      : volume_(volume),
        values_(window.values ? window.values : volume.values.data()),
        first_sample_(window.values ? window.first_sample : 0) {
    const std::size_t nx = volume.dims[0], nxy = volume.dims[0] * volume.dims[1];
    for (int q = 0; q < 8; ++q) offset_[q] = (q & 1) + nx * ((q >> 1) & 1) + nxy * ((q >> 2) & 1);
  }

  const Volume& volume() const { return volume_; }

  void load(std::size_t i, std::size_t j, std::size_t k, GridCell& out) const {
    out.index[0] = i;
    out.index[1] = j;
    out.index[2] = k;
    const double* corner0 = values_ + (volume_.index(i, j, k) - first_sample_);
    double min = INFINITY, max = -INFINITY;
    for (int q = 0; q < 8; ++q) {
      const double x = corner0[offset_[q]];
      out.cell.values[q] = x;
      min = std::min(min, x);
      max = std::max(max, x);
    }
    out.min = min;
    out.max = max;
  }

  // The smallest and largest corner value of cell (i, j, k).
  void range(std::size_t i, std::size_t j, std::size_t k, double& min, double& max) const {
    const double* corner0 = values_ + (volume_.index(i, j, k) - first_sample_);
    min = INFINITY;
    max = -INFINITY;
    for (int q = 0; q < 8; ++q) {
      min = std::min(min, corner0[offset_[q]]);
      max = std::max(max, corner0[offset_[q]]);
    }
  }

 private:
  const Volume& volume_;
  const double* values_;
  std::size_t first_sample_;
  std::size_t offset_[8];  // of corner q's sample from corner 0's in Volume::values
};

}  // namespace tptd::volume
