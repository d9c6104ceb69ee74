#pragma once
// Reading scalar volumes. Every reader returns a tptd::Volume with values converted exactly to
// double, x fastest, and throws InputError("<path>: <problem>") on any bad input. See
// docs/file-formats.md for what each format supports.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "tptd/io/errors.h"
#include "tptd/volume.h"

namespace tptd::io {

// Sample types of input files. The first five are the ones the CLI documents; int8, int32 and
// uint32 are accepted too (they also convert exactly to double).
enum class SampleType { uint8, int16, uint16, float32, float64, int8, int32, uint32 };

// "uint8", "int16", "uint16", "float32", "float64", "int8", "int32", "uint32". Returns false (and
// leaves `out` alone) for anything else.
bool parse_sample_type(std::string_view name, SampleType& out);
std::string_view sample_type_name(SampleType type);
std::size_t sample_type_size(SampleType type);

// The largest volume any reader accepts: 2^34 samples (128 GiB of doubles).
inline constexpr std::size_t kMaxSamples = std::size_t{1} << 34;

struct RawOptions {
  std::array<std::size_t, 3> dims{};
  SampleType type = SampleType::uint8;
  bool big_endian = false;
  std::size_t header_bytes = 0;  // bytes skipped at the start of the file
  std::array<double, 3> spacing{1, 1, 1};
  std::array<double, 3> origin{0, 0, 0};
};

// A headerless file of dims[0]*dims[1]*dims[2] samples, x fastest. The file size must be exactly
// header_bytes + samples * sample size (anything else is reported, it usually means wrong dims).
Volume read_raw(const std::string& path, const RawOptions& options);

// By extension (case-insensitive): .nii .nii.gz (NIfTI-1), .nrrd .nhdr (NRRD), .mha .mhd
// (MetaImage), .vti (VTK XML ImageData).
Volume read_volume(const std::string& path);

// The format readers behind read_volume, for callers that know the format.
Volume read_nifti(const std::string& path);
Volume read_nrrd(const std::string& path);
Volume read_metaimage(const std::string& path);
Volume read_vti(const std::string& path);

}  // namespace tptd::io
