// Sample types, raw volumes, and the dispatch by extension.
#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "volume_layout.h"

namespace tptd::io {

using detail::fail;

bool parse_sample_type(std::string_view name, SampleType& out) {
  static const std::pair<std::string_view, SampleType> kNames[] = {
      {"uint8", SampleType::uint8},     {"int16", SampleType::int16},
      {"uint16", SampleType::uint16},   {"float32", SampleType::float32},
      {"float64", SampleType::float64}, {"int8", SampleType::int8},
      {"int32", SampleType::int32},     {"uint32", SampleType::uint32}};
  for (const auto& [n, t] : kNames)
    if (n == name) {
      out = t;
      return true;
    }
  return false;
}

std::string_view sample_type_name(SampleType type) {
  switch (type) {
    case SampleType::uint8:
      return "uint8";
    case SampleType::int16:
      return "int16";
    case SampleType::uint16:
      return "uint16";
    case SampleType::float32:
      return "float32";
    case SampleType::float64:
      return "float64";
    case SampleType::int8:
      return "int8";
    case SampleType::int32:
      return "int32";
    case SampleType::uint32:
      return "uint32";
  }
  return "?";
}

std::size_t sample_type_size(SampleType type) {
  return tptd::sample_bytes(type);
}

namespace detail {

VolumeLayout raw_layout(const std::string& path, const RawOptions& options) {
  const std::size_t n = checked_sample_count(options.dims, path);
  const std::size_t bytes = checked_bytes(n, sample_type_size(options.type), path);
  std::size_t expected;
  if (__builtin_add_overflow(bytes, options.header_bytes, &expected))
    fail(path, "data size overflows");
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    fail(path, std::string("cannot open: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) fail(path, "not a regular file");
  VolumeLayout layout;
  layout.path = layout.data_label = path;
  layout.data = std::make_shared<const InputFile>(path);
  const std::size_t file_size = layout.data->size();
  const std::string shape =
      std::to_string(options.dims[0]) + "x" + std::to_string(options.dims[1]) + "x" +
      std::to_string(options.dims[2]) + " " + std::string(sample_type_name(options.type)) +
      " needs " + std::to_string(expected);
  if (file_size < expected)
    fail(path, "truncated data: " + shape + " bytes, the file has " + std::to_string(file_size));
  if (file_size > expected)
    fail(path, "file has " + std::to_string(file_size) + " bytes but " + shape +
                   " (wrong --dims, --type or header size?)");
  layout.dims = options.dims;
  layout.spacing = options.spacing;
  layout.origin = options.origin;
  layout.type = options.type;
  layout.big_endian = options.big_endian;
  layout.data_offset = options.header_bytes;
  layout.data_size = bytes;
  finish_layout(layout);
  return layout;
}

VolumeFormat volume_format(const std::string& path) {
  if (ends_with_ci(path, ".nii") || ends_with_ci(path, ".nii.gz")) return VolumeFormat::nifti;
  if (ends_with_ci(path, ".nrrd") || ends_with_ci(path, ".nhdr")) return VolumeFormat::nrrd;
  if (ends_with_ci(path, ".mha") || ends_with_ci(path, ".mhd")) return VolumeFormat::metaimage;
  if (ends_with_ci(path, ".vti")) return VolumeFormat::vti;
  fail(path,
       "unknown volume format (expected .nii, .nii.gz, .nrrd, .nhdr, .mha, .mhd or .vti; "
       "raw files need --dims and --type)");
}

}  // namespace detail

Volume read_raw(const std::string& path, const RawOptions& options) {
  return detail::read_layout(detail::raw_layout(path, options));
}

Volume read_volume(const std::string& path) {
  switch (detail::volume_format(path)) {
    case detail::VolumeFormat::nifti:
      return read_nifti(path);
    case detail::VolumeFormat::nrrd:
      return read_nrrd(path);
    case detail::VolumeFormat::metaimage:
      return read_metaimage(path);
    case detail::VolumeFormat::vti:
      break;
  }
  return read_vti(path);
}

}  // namespace tptd::io
