// Sample types, raw volumes, and the dispatch by extension.
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "io_internal.h"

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
  switch (type) {
    case SampleType::uint8:
    case SampleType::int8:
      return 1;
    case SampleType::int16:
    case SampleType::uint16:
      return 2;
    case SampleType::float32:
    case SampleType::int32:
    case SampleType::uint32:
      return 4;
    case SampleType::float64:
      return 8;
  }
  return 1;
}

Volume read_raw(const std::string& path, const RawOptions& options) {
  const std::size_t n = detail::checked_sample_count(options.dims, path);
  const std::size_t bytes = detail::checked_bytes(n, sample_type_size(options.type), path);
  std::size_t expected;
  if (__builtin_add_overflow(bytes, options.header_bytes, &expected))
    fail(path, "data size overflows");
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    fail(path, std::string("cannot open: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) fail(path, "not a regular file");
  const auto file_size = static_cast<std::size_t>(st.st_size);
  if (file_size < expected)
    fail(path, "truncated data: " + std::to_string(options.dims[0]) + "x" +
                   std::to_string(options.dims[1]) + "x" + std::to_string(options.dims[2]) + " " +
                   std::string(sample_type_name(options.type)) + " needs " +
                   std::to_string(expected) + " bytes, the file has " + std::to_string(file_size));
  if (file_size > expected)
    fail(path, "file has " + std::to_string(file_size) + " bytes but " +
                   std::to_string(options.dims[0]) + "x" + std::to_string(options.dims[1]) + "x" +
                   std::to_string(options.dims[2]) + " " +
                   std::string(sample_type_name(options.type)) + " needs " +
                   std::to_string(expected) + " (wrong --dims, --type or header size?)");
  const std::string data = detail::read_file(path);
  if (data.size() != expected) fail(path, "file changed while reading");
  detail::MemorySource source(data.data() + options.header_bytes, bytes);
  auto values = detail::decode_samples(source, options.type, options.big_endian, n, path);
  return detail::make_volume(options.dims, options.spacing, options.origin, std::move(values),
                             path);
}

Volume read_volume(const std::string& path) {
  using detail::ends_with_ci;
  if (ends_with_ci(path, ".nii") || ends_with_ci(path, ".nii.gz")) return read_nifti(path);
  if (ends_with_ci(path, ".nrrd") || ends_with_ci(path, ".nhdr")) return read_nrrd(path);
  if (ends_with_ci(path, ".mha") || ends_with_ci(path, ".mhd")) return read_metaimage(path);
  if (ends_with_ci(path, ".vti")) return read_vti(path);
  fail(path,
       "unknown volume format (expected .nii, .nii.gz, .nrrd, .nhdr, .mha, .mhd or .vti; "
       "raw files need --dims and --type)");
}

}  // namespace tptd::io
