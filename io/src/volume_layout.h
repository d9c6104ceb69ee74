#pragma once
// Where a volume file keeps its samples (not installed): each format's header is parsed once into
// a VolumeLayout (read_nifti.cpp, read_nrrd.cpp, read_metaimage.cpp, read_volume.cpp for raw),
// and both the whole readers (read_layout) and the layer sources (read_volume_layers.cpp) read
// the samples from it. Every check of the header and of the file's size is made while the layout
// is built, before anything sample-sized is allocated.
#include <array>
#include <cstddef>
#include <memory>
#include <string>

#include "input_file.h"
#include "io_internal.h"
#include "tptd/io/read_volume.h"
#include "tptd/volume.h"

namespace tptd::io::detail {

enum class SampleEncoding {
  raw,         // samples stored as they are: seekable
  compressed,  // a zlib or gzip stream: read in order
  ascii,       // whitespace-separated numbers
};

struct VolumeLayout {
  std::string path;  // the file the caller named; header problems are reported against it
  std::array<std::size_t, 3> dims{0, 0, 0};
  std::array<double, 3> spacing{1, 1, 1};
  std::array<double, 3> origin{0, 0, 0};
  std::size_t samples = 0;  // dims[0] * dims[1] * dims[2], checked
  SampleType type = SampleType::uint8;
  bool big_endian = false;
  SampleEncoding encoding = SampleEncoding::raw;
  // The file holding the samples (the header file itself when they are attached) and the label
  // problems with the samples are reported against: `path`, or "<path>: data file '<file>'".
  std::shared_ptr<const InputFile> data;
  std::string data_label;
  // The data's bytes in `data`: the samples (raw; at least their size), the stream (compressed),
  // the text (ascii).
  std::size_t data_offset = 0, data_size = 0;
  // compressed: bytes of the inflated stream before the first sample, and the problem reported
  // when the stream ends inside them.
  std::size_t inflated_skip = 0;
  std::string inflated_skip_problem;
  // NIfTI scl_slope / scl_inter: value = slope * stored + inter.
  bool scaled = false;
  double slope = 1, inter = 0;
};

// The last step of every layout parser: checks the sizes (samples <= kMaxSamples, no overflow),
// spacing (finite, > 0) and origin (finite), and that the data can hold the samples (raw: the
// bytes present; compressed: deflate's largest expansion of the stream). Sets `samples`.
void finish_layout(VolumeLayout& layout);

// The parsers, one per format; InputError for anything the format's reader refuses.
VolumeLayout nifti_layout(const std::string& path);
VolumeLayout nrrd_layout(const std::string& path);
VolumeLayout metaimage_layout(const std::string& path);
VolumeLayout raw_layout(const std::string& path, const RawOptions& options);

// The samples' bytes in order from the first sample (raw or compressed layouts; a compressed
// stream is inflated past `inflated_skip`).
std::unique_ptr<ByteSource> open_samples(const VolumeLayout& layout);

// Applies NIfTI scaling to `count` values whose first is sample `first` of the volume;
// InputError "sample <i> is infinite after scl_slope/scl_inter".
void scale_samples(const VolumeLayout& layout, double* values, std::size_t count,
                   std::size_t first);

// The whole volume (what read_nifti, read_nrrd, read_metaimage and read_raw return).
Volume read_layout(const VolumeLayout& layout);

// The format read_volume picks by extension; InputError "unknown volume format" otherwise.
enum class VolumeFormat { nifti, nrrd, metaimage, vti };
VolumeFormat volume_format(const std::string& path);

}  // namespace tptd::io::detail
