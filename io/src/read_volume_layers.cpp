// Layer sources on volume files: by seeking (raw layouts), by inflating in order (compressed
// layouts), or from the whole volume (ascii layouts, VTI). The layouts and every check come from
// the readers' parsers (volume_layout.h).
#include "tptd/io/read_volume_layers.h"

#include <cstring>
#include <new>
#include <stdexcept>
#include <vector>

#include "volume_layout.h"

namespace tptd::io {

namespace {

using detail::VolumeLayout;

// std::out_of_range unless layers [k0, k0 + count) are in the volume.
void check_range(const VolumeGrid& grid, std::size_t k0, std::size_t count,
                 const std::string& path) {
  const std::size_t nz = grid.dims[2];
  if (count > nz || k0 > nz - count)
    throw std::out_of_range(path + ": read_layers(" + std::to_string(k0) + ", " +
                            std::to_string(count) + ") is past the last layer (the volume has " +
                            std::to_string(nz) + ")");
}

// Layers of a raw or compressed layout: the stored samples of one call in one buffer, then
// converted to double.
class StoredLayers : public LayerSource {
 public:
  explicit StoredLayers(VolumeLayout layout)
      : layout_(std::move(layout)),
        layer_bytes_(layout_.dims[0] * layout_.dims[1] * sample_type_size(layout_.type)) {
    grid_ = VolumeGrid{layout_.dims, layout_.spacing, layout_.origin};
  }

  void read_layers(std::size_t k0, std::size_t count, double* out) final {
    check_range(grid_, k0, count, layout_.path);
    if (count == 0) return;
    try {
      buffer_.resize(count * layer_bytes_);
    } catch (const std::bad_alloc&) {
      detail::fail(layout_.data_label, "out of memory for " + std::to_string(count) + " layers");
    }
    fetch(k0, count, buffer_.data());
    const std::size_t plane = layout_.dims[0] * layout_.dims[1];
    detail::convert_samples(buffer_.data(), count * plane, layout_.type, layout_.big_endian,
                            k0 * plane, layout_.data_label, out);
    detail::scale_samples(layout_, out, count * plane, k0 * plane);
  }

  // What read_volume keeps: the stored type, doubles after NIfTI scaling.
  std::size_t stored_sample_bytes() const final {
    return layout_.scaled ? sizeof(double) : sample_type_size(layout_.type);
  }

 protected:
  // Layers [k0, k0 + count) as stored into `stored` (count * layer_bytes_ bytes).
  virtual void fetch(std::size_t k0, std::size_t count, char* stored) = 0;

  // The data ended after `got` bytes of samples.
  [[noreturn]] void fail_short(std::size_t got) const {
    detail::fail_short_samples(layout_.data_label, layout_.samples * sample_type_size(layout_.type),
                               got);
  }

  const VolumeLayout layout_;
  const std::size_t layer_bytes_;

 private:
  std::vector<char> buffer_;
};

class SeekLayers final : public StoredLayers {
 public:
  using StoredLayers::StoredLayers;

 private:
  void fetch(std::size_t k0, std::size_t count, char* stored) override {
    const std::size_t at = k0 * layer_bytes_, bytes = count * layer_bytes_;
    const std::size_t got = layout_.data->read_at(layout_.data_offset + at, stored, bytes);
    if (got != bytes) fail_short(at + got);  // the file shrank since it was opened
  }
};

class InflateLayers final : public StoredLayers {
 public:
  explicit InflateLayers(VolumeLayout layout) : StoredLayers(std::move(layout)) { restart(); }

 private:
  void restart() {
    stream_ = detail::open_samples(layout_);
    next_ = 0;
    cached_.clear();
  }

  void fetch(std::size_t k0, std::size_t count, char* stored) override {
    try {
      const bool cached = stream_ && !cached_.empty() && k0 + 1 == next_;
      if (!stream_ || (!cached && k0 < next_)) restart();
      std::size_t from = k0;
      if (cached) {
        std::memcpy(stored, cached_.data(), layer_bytes_);
        from = k0 + 1;
      } else if (k0 > next_) {
        advance(nullptr, k0 - next_);
      }
      advance(stored + (from - k0) * layer_bytes_, k0 + count - from);
      cached_.assign(stored + (count - 1) * layer_bytes_, stored + count * layer_bytes_);
    } catch (...) {
      stream_.reset();  // where the stream stopped is unknown: the next call starts over
      throw;
    }
  }

  // Inflates the next `layers` layers into `to`, or discards them when `to` is null.
  void advance(char* to, std::size_t layers) {
    const std::size_t bytes = layers * layer_bytes_;
    const std::size_t got = to ? stream_->read(to, bytes) : stream_->skip(bytes);
    if (got != bytes) fail_short(next_ * layer_bytes_ + got);
    next_ += layers;
  }

  std::unique_ptr<detail::ByteSource> stream_;  // null after a failed call
  std::size_t next_ = 0;                        // the stream is at the start of this layer
  std::vector<char> cached_;                    // layer next_ - 1 as stored, once there is one
};

// A volume read whole by its format's reader, served from memory.
class WholeLayers final : public LayerSource {
 public:
  WholeLayers(Volume volume, std::string path)
      : volume_(std::move(volume)), layers_(volume_), path_(std::move(path)) {
    grid_ = layers_.grid();
  }
  void read_layers(std::size_t k0, std::size_t count, double* out) override {
    check_range(grid_, k0, count, path_);
    layers_.read_layers(k0, count, out);
  }
  std::size_t stored_sample_bytes() const override { return layers_.stored_sample_bytes(); }

 private:
  const Volume volume_;
  VolumeLayers layers_;  // on volume_
  const std::string path_;
};

std::unique_ptr<LayerSource> layers_of(VolumeLayout layout) {
  switch (layout.encoding) {
    case detail::SampleEncoding::raw:
      return std::make_unique<SeekLayers>(std::move(layout));
    case detail::SampleEncoding::compressed:
      return std::make_unique<InflateLayers>(std::move(layout));
    case detail::SampleEncoding::ascii:
      break;
  }
  return std::make_unique<WholeLayers>(detail::read_layout(layout), layout.path);
}

}  // namespace

std::unique_ptr<LayerSource> open_volume_layers(const std::string& path) {
  switch (detail::volume_format(path)) {
    case detail::VolumeFormat::nifti:
      return layers_of(detail::nifti_layout(path));
    case detail::VolumeFormat::nrrd:
      return layers_of(detail::nrrd_layout(path));
    case detail::VolumeFormat::metaimage:
      return layers_of(detail::metaimage_layout(path));
    case detail::VolumeFormat::vti:
      break;
  }
  return std::make_unique<WholeLayers>(read_vti(path), path);
}

std::unique_ptr<LayerSource> open_raw_layers(const std::string& path, const RawOptions& options) {
  return layers_of(detail::raw_layout(path, options));
}

}  // namespace tptd::io
