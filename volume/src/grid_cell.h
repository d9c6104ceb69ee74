#pragma once
// The cells of a volume's sample grid: cell (i, j, k) spans samples (i..i+1, j..j+1, k..k+1); its
// corner q = x + 2y + 4z is sample (i + x, j + y, k + z).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "tptd/cell.h"
#include "tptd/volume.h"

namespace tptd::volume {

// The samples a sweep reads: values[s - first_sample] is sample s (its global index), stored as
// `type`. The whole volume's values, or a slab of z layers when streaming (stream_mesh.h).
struct SampleWindow {
  const void* values = nullptr;
  SampleType type = SampleType::float64;
  std::size_t first_sample = 0;
};

struct GridCell {
  std::size_t index[3] = {0, 0, 0};  // (i, j, k)
  Cell cell;                         // the 8 corner values
  double min = INFINITY, max = -INFINITY;
};

// Reads cells off the samples in their stored type: a cell's 8 corners are converted to double
// when it is loaded (one switch on the type per cell, then a loop typed on it).
class GridCells {
 public:
  // `volume` gives the grid (dims, spacing, origin); the samples come from `window`, or from
  // volume.values when window.values is null.
  explicit GridCells(const Volume& volume, SampleWindow window = {})
      : volume_(volume),
        values_(window.values ? window.values : volume.values.visit([](auto s) {
          return static_cast<const void*>(s.data());
        })),
        type_(window.values ? window.type : volume.values.type()),
        first_sample_(window.values ? window.first_sample : 0) {
    const std::size_t nx = volume.dims[0], nxy = volume.dims[0] * volume.dims[1];
    for (int q = 0; q < 8; ++q) offset_[q] = (q & 1) + nx * ((q >> 1) & 1) + nxy * ((q >> 2) & 1);
  }

  const Volume& volume() const { return volume_; }

  void load(std::size_t i, std::size_t j, std::size_t k, GridCell& out) const {
    out.index[0] = i;
    out.index[1] = j;
    out.index[2] = k;
    dispatch([&](auto tag) { load_typed(tag, volume_.index(i, j, k) - first_sample_, out); });
  }

  // The smallest and largest corner value of cell (i, j, k).
  void range(std::size_t i, std::size_t j, std::size_t k, double& min, double& max) const {
    min = INFINITY;
    max = -INFINITY;
    dispatch([&](auto tag) { range_typed(tag, volume_.index(i, j, k) - first_sample_, min, max); });
  }

 private:
  template <class T>
  struct Tag {};

  template <class F>
  void dispatch(const F& f) const {
    switch (type_) {
      case SampleType::uint8:
        return f(Tag<std::uint8_t>{});
      case SampleType::int16:
        return f(Tag<std::int16_t>{});
      case SampleType::uint16:
        return f(Tag<std::uint16_t>{});
      case SampleType::float32:
        return f(Tag<float>{});
      case SampleType::float64:
        return f(Tag<double>{});
      case SampleType::int8:
        return f(Tag<std::int8_t>{});
      case SampleType::int32:
        return f(Tag<std::int32_t>{});
      case SampleType::uint32:
        return f(Tag<std::uint32_t>{});
    }
  }

  template <class T>
  void load_typed(Tag<T>, std::size_t first, GridCell& out) const {
    const T* corner0 = static_cast<const T*>(values_) + first;
    double min = INFINITY, max = -INFINITY;
    for (int q = 0; q < 8; ++q) {
      const double x = double(corner0[offset_[q]]);
      out.cell.values[q] = x;
      min = std::min(min, x);
      max = std::max(max, x);
    }
    out.min = min;
    out.max = max;
  }

  template <class T>
  void range_typed(Tag<T>, std::size_t first, double& min, double& max) const {
    const T* corner0 = static_cast<const T*>(values_) + first;
    for (int q = 0; q < 8; ++q) {
      const double x = double(corner0[offset_[q]]);
      min = std::min(min, x);
      max = std::max(max, x);
    }
  }

  const Volume& volume_;
  const void* values_;
  SampleType type_;
  std::size_t first_sample_;
  std::size_t offset_[8];  // of corner q's sample from corner 0's in Volume::values
};

}  // namespace tptd::volume
