#pragma once
// A scalar volume on a rectilinear grid: nx*ny*nz samples, x fastest.
// Sample (i,j,k) sits at origin + (i*spacing[0], j*spacing[1], k*spacing[2]).
// Start here: Volume, the input of volume/'s functions (io/'s read_volume fills it).
#include <array>
#include <cstddef>

#include "tptd/samples.h"

namespace tptd {

struct Volume {
  std::array<std::size_t, 3> dims{0, 0, 0};
  std::array<double, 3> spacing{1, 1, 1};
  std::array<double, 3> origin{0, 0, 0};
  // dims[0]*dims[1]*dims[2], index i + nx*(j + ny*k), in the type they were read in
  // (samples.h; float64 when built from doubles).
  Samples values;

  // index and at do not check i < dims[0], j < dims[1], k < dims[2].
  std::size_t index(std::size_t i, std::size_t j, std::size_t k) const {
    return i + dims[0] * (j + dims[1] * k);
  }
  // One dispatch on the sample type per call: hot loops use values.visit (samples.h).
  double at(std::size_t i, std::size_t j, std::size_t k) const { return values[index(i, j, k)]; }
};

}  // namespace tptd
