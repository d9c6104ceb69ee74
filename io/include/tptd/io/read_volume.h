#pragma once
// Reading scalar volumes. Every reader returns a tptd::Volume with its samples in the file's type
// (core's Samples; doubles after NIfTI scaling and for ascii data), x fastest, and throws
// InputError("<path>: <problem>") on any bad input. See docs/file-formats.md for what each format
// supports. Every reader refuses a size 0 axis, more than kMaxSamples samples, a spacing not finite
// and > 0, a non-finite origin and NaN/Inf samples.
//
// Start here for tptd_io (namespace tptd::io), the file formats: read_volume (here) and read_raw
// read volumes (read_volume_layers.h reads them z layer by layer); write_mesh.h writes TetMesh /
// TriMesh, write_volume.h a Volume; read_mesh.h reads meshes back; every writer goes through
// atomic_file.h; errors.h holds the two exceptions. tptd_io depends on core's plain types and
// LayerSource only (zlib is private to it).
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "tptd/io/errors.h"
#include "tptd/volume.h"

namespace tptd::io {

// Sample types of input files (core's, samples.h). The first five are the ones the CLI documents;
// int8, int32 and uint32 are accepted too. The readers keep the samples in the file's type.
using SampleType = ::tptd::SampleType;

// "uint8", "int16", "uint16", "float32", "float64", "int8", "int32", "uint32". Returns false (and
// leaves `out` alone) for anything else.
// @param[in]  name  a type name as listed (exact)
// @param[out] out   the type
bool parse_sample_type(std::string_view name, SampleType& out);
std::string_view sample_type_name(SampleType type);  // the inverse of parse_sample_type
std::size_t sample_type_size(SampleType type);       // bytes per sample: 1, 2, 4 or 8

// The largest volume any reader accepts: 2^34 samples (16 GiB of uint8, 128 GiB of doubles).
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
// @param[in] path     a regular file
// @param[in] options  the layout the file has no header for
// @return  the volume with options' dims, spacing and origin
// @throws InputError  for a missing or short/long file, bad dims or geometry, NaN/Inf samples
Volume read_raw(const std::string& path, const RawOptions& options);

// By extension (case-insensitive): .nii .nii.gz (NIfTI-1), .nrrd .nhdr (NRRD), .mha .mhd
// (MetaImage), .vti (VTK XML ImageData).
// @param[in] path  the file; a header (.nhdr, .mhd) may name a data file beside it
// @return  the samples, with the file's spacing and origin
// @throws InputError  for an unknown extension or anything the format's reader refuses
Volume read_volume(const std::string& path);

// The format readers behind read_volume, for callers that know the format (the extension is not
// checked). Each takes the file's path and throws InputError as read_volume does.
Volume read_nifti(const std::string& path);
Volume read_nrrd(const std::string& path);
Volume read_metaimage(const std::string& path);
Volume read_vti(const std::string& path);

}  // namespace tptd::io
