#include "volume_layout.h"

#include <algorithm>
#include <cmath>

namespace tptd::io::detail {

void finish_layout(VolumeLayout& layout) {
  layout.samples = checked_sample_count(layout.dims, layout.path);
  check_geometry(layout.spacing, layout.origin, layout.path);
  if (layout.encoding == SampleEncoding::raw) {
    check_samples_fit(layout.samples, layout.type, layout.data_size, layout.data_label);
  } else if (layout.encoding == SampleEncoding::compressed) {
    const std::size_t bound = inflated_bound(layout.data_size);
    check_samples_fit(layout.samples, layout.type, bound - std::min(bound, layout.inflated_skip),
                      layout.data_label);
  }
}

std::unique_ptr<ByteSource> open_samples(const VolumeLayout& layout) {
  auto file = std::make_unique<FileSource>(layout.data, layout.data_offset, layout.data_size);
  if (layout.encoding == SampleEncoding::raw) return file;
  if (layout.encoding != SampleEncoding::compressed)
    fail(layout.path, "internal error: ascii samples have no byte source");
  auto inflated = std::make_unique<InflateSource>(std::move(file), layout.data_label);
  if (inflated->skip(layout.inflated_skip) != layout.inflated_skip)
    fail(layout.data_label, layout.inflated_skip_problem);
  return inflated;
}

void scale_samples(const VolumeLayout& layout, double* values, std::size_t count,
                   std::size_t first) {
  if (!layout.scaled) return;
  for (std::size_t i = 0; i < count; ++i) {
    values[i] = layout.slope * values[i] + layout.inter;
    if (!std::isfinite(values[i]))
      fail(layout.path,
           "sample " + std::to_string(first + i) + " is infinite after scl_slope/scl_inter");
  }
}

Volume read_layout(const VolumeLayout& layout) {
  Samples samples;
  if (layout.encoding == SampleEncoding::ascii) {
    const std::string text = layout.data->read_string(layout.data_offset, layout.data_size);
    std::vector<double> values = decode_ascii_samples(text, layout.samples, layout.data_label);
    scale_samples(layout, values.data(), values.size(), 0);
    samples = std::move(values);
  } else if (!layout.scaled) {  // kept in the stored type
    const auto source = open_samples(layout);
    samples = decode_stored_samples(*source, layout.type, layout.big_endian, layout.samples,
                                    layout.data_label);
  } else {  // NIfTI scaling makes doubles
    const auto source = open_samples(layout);
    std::vector<double> values =
        decode_samples(*source, layout.type, layout.big_endian, layout.samples, layout.data_label);
    scale_samples(layout, values.data(), values.size(), 0);
    samples = std::move(values);
  }
  return make_volume(layout.dims, layout.spacing, layout.origin, std::move(samples), layout.path);
}

}  // namespace tptd::io::detail
