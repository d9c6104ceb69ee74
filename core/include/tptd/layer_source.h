#pragma once
// A volume read z layer by z layer, for the streaming sweep (volume/'s stream_mesh.h), which holds
// only a slab of layers at a time. io/ opens one on a file (open_volume_layers), volume/ on a
// synthetic volume (synthetic_layers) or on an in-memory Volume (VolumeLayers, below).
// Start here: LayerSource::grid() and read_layers().
#include <array>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "tptd/volume.h"

namespace tptd {

// A volume's grid without its samples: Volume's dims, spacing and origin.
struct VolumeGrid {
  std::array<std::size_t, 3> dims{0, 0, 0};
  std::array<double, 3> spacing{1, 1, 1};
  std::array<double, 3> origin{0, 0, 0};
};

class LayerSource {
 public:
  virtual ~LayerSource() = default;

  const VolumeGrid& grid() const { return grid_; }

  // Writes z layers [k0, k0 + count) into out: count * dims[0] * dims[1] doubles, x fastest, each
  // the exact value of the sample. Calls come with k0 increasing; a layer may be asked again
  // (the first layer of a slab is the last of the slab before), and a call may skip layers (a
  // source that cannot seek reads past them). Throws (io::InputError for files) on a short or bad
  // file and on a NaN/Inf sample; k0 + count > dims[2] is std::out_of_range.
  // @param[in]  k0     the first layer, < dims[2]
  // @param[in]  count  layers, k0 + count <= dims[2]
  // @param[out] out    count * dims[0] * dims[1] doubles
  virtual void read_layers(std::size_t k0, std::size_t count, double* out) = 0;

  // Bytes per sample of the volume held whole in memory (io::read_volume's Samples: 1 for uint8
  // ... 8 for float64 and for anything a reader makes doubles of); for memory estimates only.
  virtual std::size_t stored_sample_bytes() const = 0;

 protected:
  VolumeGrid grid_;
};

// The layers of an in-memory Volume (not copied: `volume` must outlive this).
class VolumeLayers final : public LayerSource {
 public:
  explicit VolumeLayers(const Volume& volume) : volume_(volume) {
    grid_ = VolumeGrid{volume.dims, volume.spacing, volume.origin};
  }
  void read_layers(std::size_t k0, std::size_t count, double* out) override {
    const std::size_t plane = grid_.dims[0] * grid_.dims[1];
    if (k0 + count > grid_.dims[2]) throw std::out_of_range("read_layers: past the last layer");
    volume_.values.visit([&](auto samples) {
      const auto* from = samples.data() + k0 * plane;
      for (std::size_t s = 0; s < count * plane; ++s) out[s] = double(from[s]);
    });
  }
  std::size_t stored_sample_bytes() const override { return sample_bytes(volume_.values.type()); }

 private:
  const Volume& volume_;
};

}  // namespace tptd
