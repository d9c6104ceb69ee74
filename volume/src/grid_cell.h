#pragma once
// One cell of the sample grid: cell (i, j, k) spans samples (i..i+1, j..j+1, k..k+1); its corner
// q = x + 2y + 4z is sample (i + x, j + y, k + z).
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "tptd/cell.h"
#include "tptd/volume.h"

namespace tptd::volume {

struct GridCell {
  std::size_t index[3] = {0, 0, 0};  // (i, j, k)
  Cell cell;                         // the 8 corner values
  double min = INFINITY, max = -INFINITY;
};

inline double corner_sample(const Volume& v, std::size_t i, std::size_t j, std::size_t k, int q) {
  return v.at(i + (q & 1), j + ((q >> 1) & 1), k + ((q >> 2) & 1));
}

inline void load_cell(const Volume& v, std::size_t i, std::size_t j, std::size_t k, GridCell& out) {
  out.index[0] = i;
  out.index[1] = j;
  out.index[2] = k;
  out.min = INFINITY;
  out.max = -INFINITY;
  for (int q = 0; q < 8; ++q) {
    const double x = corner_sample(v, i, j, k, q);
    out.cell.values[q] = x;
    out.min = std::min(out.min, x);
    out.max = std::max(out.max, x);
  }
}

// The smallest and largest corner value of cell (i, j, k).
inline void cell_range(const Volume& v, std::size_t i, std::size_t j, std::size_t k, double& min,
                       double& max) {
  min = INFINITY;
  max = -INFINITY;
  for (int q = 0; q < 8; ++q) {
    const double x = corner_sample(v, i, j, k, q);
    min = std::min(min, x);
    max = std::max(max, x);
  }
}

}  // namespace tptd::volume
