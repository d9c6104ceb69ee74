// NIfTI-1 single-file volumes (.nii, and gzip-compressed .nii.gz; compression is detected from the
// bytes, not the name). Parsed here directly from the 348-byte header.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <memory>

#include "volume_layout.h"

namespace tptd::io {

using detail::fail;

namespace {

struct HeaderView {
  const unsigned char* h;
  bool swap;
  template <typename T>
  T get(std::size_t offset) const {
    unsigned char b[sizeof(T)];
    std::memcpy(b, h + offset, sizeof(T));
    if (swap) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }
};

}  // namespace

namespace detail {

VolumeLayout nifti_layout(const std::string& path) {
  VolumeLayout layout;
  layout.path = layout.data_label = path;
  const auto file = std::make_shared<const InputFile>(path);
  layout.data = file;
  unsigned char gzip_magic[2] = {0, 0};
  const bool gz = file->read_at(0, reinterpret_cast<char*>(gzip_magic), 2) == 2 &&
                  gzip_magic[0] == 0x1f && gzip_magic[1] == 0x8b;
  std::unique_ptr<ByteSource> source = std::make_unique<FileSource>(file, 0, file->size());
  if (gz) source = std::make_unique<InflateSource>(std::move(source), path);

  unsigned char header[348];
  const std::size_t got = source->read(reinterpret_cast<char*>(header), sizeof header);
  if (got < 4) fail(path, "not a NIfTI file (too short for a header)");
  std::int32_t sizeof_hdr;
  std::memcpy(&sizeof_hdr, header, 4);
  const std::int32_t swapped =
      static_cast<std::int32_t>(__builtin_bswap32(static_cast<std::uint32_t>(sizeof_hdr)));
  bool swap;
  if (sizeof_hdr == 348) {
    swap = false;
  } else if (swapped == 348) {
    swap = true;
  } else if (sizeof_hdr == 540 || swapped == 540) {
    fail(path, "NIfTI-2 files are not supported (only NIfTI-1)");
  } else {
    fail(path,
         "not a NIfTI-1 file (sizeof_hdr is " + std::to_string(sizeof_hdr) + ", expected 348)");
  }
  if (got < sizeof header)
    fail(path, "truncated NIfTI header (" + std::to_string(got) + " of 348 bytes)");
  const HeaderView hv{header, swap};

  const std::string magic(reinterpret_cast<const char*>(header + 344), 4);
  if (magic == std::string("ni1\0", 4))
    fail(path, "two-file NIfTI (.hdr/.img) is not supported; convert to a single .nii");
  if (magic != std::string("n+1\0", 4))
    fail(path, "bad NIfTI magic " + detail::quote(magic) + " (expected 'n+1')");

  const int ndim = hv.get<std::int16_t>(40);
  if (ndim < 1 || ndim > 7)
    fail(path, "bad NIfTI dim[0] = " + std::to_string(ndim) + " (must be 1..7)");
  std::vector<std::size_t> sizes;
  for (int a = 1; a <= ndim; ++a) {
    const int d = hv.get<std::int16_t>(40 + 2 * a);
    if (d < 1) fail(path, "bad NIfTI dim[" + std::to_string(a) + "] = " + std::to_string(d));
    sizes.push_back(static_cast<std::size_t>(d));
  }
  const auto dims = detail::to_3d_dims(sizes, path, "dim");

  const int datatype = hv.get<std::int16_t>(70);
  const int bitpix = hv.get<std::int16_t>(72);
  SampleType type;
  switch (datatype) {
    case 2:
      type = SampleType::uint8;
      break;
    case 4:
      type = SampleType::int16;
      break;
    case 8:
      type = SampleType::int32;
      break;
    case 16:
      type = SampleType::float32;
      break;
    case 64:
      type = SampleType::float64;
      break;
    case 256:
      type = SampleType::int8;
      break;
    case 512:
      type = SampleType::uint16;
      break;
    case 768:
      type = SampleType::uint32;
      break;
    default:
      fail(path, "unsupported NIfTI datatype " + std::to_string(datatype) +
                     " (supported: uint8, int8, int16, uint16, int32, uint32, float32, float64)");
  }
  if (bitpix != 0 && static_cast<std::size_t>(bitpix) != 8 * sample_type_size(type))
    fail(path, "NIfTI bitpix " + std::to_string(bitpix) + " does not match datatype " +
                   std::to_string(datatype));

  std::array<double, 3> spacing{1, 1, 1};
  for (int a = 0; a < 3; ++a) {
    if (a >= ndim) break;  // pixdim of absent axes is meaningless
    const double p = hv.get<float>(80 + 4 * a);
    if (!std::isfinite(p) || p == 0)
      fail(path, "bad NIfTI pixdim[" + std::to_string(a + 1) + "] = " + std::to_string(p));
    spacing[a] = std::fabs(p);
  }

  double vox_offset = hv.get<float>(108);
  if (vox_offset == 0) vox_offset = 352;  // some writers leave it 0 in single files
  if (!std::isfinite(vox_offset) || vox_offset < 348 || vox_offset != std::floor(vox_offset) ||
      vox_offset > 1e15)
    fail(path,
         "bad NIfTI vox_offset " + std::to_string(vox_offset) + " (must be an integer >= 348)");

  const double slope = hv.get<float>(112), inter = hv.get<float>(116);
  const bool scale =
      std::isfinite(slope) && slope != 0 && std::isfinite(inter) && !(slope == 1 && inter == 0);

  std::array<double, 3> origin{0, 0, 0};
  const int qform_code = hv.get<std::int16_t>(252), sform_code = hv.get<std::int16_t>(254);
  if (sform_code > 0) {
    origin = {hv.get<float>(280 + 12), hv.get<float>(296 + 12), hv.get<float>(312 + 12)};
  } else if (qform_code > 0) {
    origin = {hv.get<float>(268), hv.get<float>(272), hv.get<float>(276)};
  }

  layout.dims = dims;
  layout.spacing = spacing;
  layout.origin = origin;
  layout.type = type;
  layout.big_endian = swap != (std::endian::native == std::endian::big);
  layout.scaled = scale;
  layout.slope = slope;
  layout.inter = inter;
  const auto data_start = static_cast<std::size_t>(vox_offset);
  const char* past_the_end = "truncated NIfTI file: vox_offset is past the end";
  if (gz) {
    layout.encoding = SampleEncoding::compressed;
    layout.data_size = file->size();
    layout.inflated_skip = data_start;
    layout.inflated_skip_problem = past_the_end;
  } else {
    if (data_start > file->size()) fail(path, past_the_end);
    layout.data_offset = data_start;
    layout.data_size = file->size() - data_start;
  }
  finish_layout(layout);
  return layout;
}

}  // namespace detail

Volume read_nifti(const std::string& path) {
  return detail::read_layout(detail::nifti_layout(path));
}

}  // namespace tptd::io
