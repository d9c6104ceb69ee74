#pragma once
// Test helpers of the file layer: temporary directories, byte builders, compression, and
// test-only writers of volume files (hand-made bytes, independent of the readers).
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "tptd/io/read_volume.h"
#include "tptd/volume.h"

namespace tptd::io::test {

// A fresh directory under $TMPDIR (or /tmp), removed with its contents on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  std::vector<std::string> entries() const;  // names in the directory, sorted

 private:
  std::string path_;
};

void write_bytes(const std::string& path, const std::string& bytes);
std::string read_bytes(const std::string& path);
bool exists(const std::string& path);

std::string zlib_compress(const std::string& data);
std::string gzip_compress(const std::string& data);
std::string base64_encode(const std::string& data);

template <typename T>
void put(std::string& out, T v, bool big_endian = false) {
  unsigned char b[sizeof(T)];
  __builtin_memcpy(b, &v, sizeof(T));
  if (big_endian)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

// Every sample type, and its name for SCOPED_TRACE.
inline constexpr std::array<SampleType, 8> kAllTypes{
    SampleType::uint8, SampleType::int8,   SampleType::int16,   SampleType::uint16,
    SampleType::int32, SampleType::uint32, SampleType::float32, SampleType::float64};
std::string type_label(SampleType t);

// A copy of `bytes` with 1 to 4 random edits (a byte replaced by a random or a syntax character,
// up to 8 erased, up to 4 inserted); never empty.
std::string garbled(const std::string& bytes, std::mt19937& rng);

// A small volume whose values are exactly representable in `type` and differ from sample to
// sample; spacing and origin exactly representable as float.
Volume sample_volume(SampleType type, std::array<std::size_t, 3> dims = {3, 4, 5});
// The samples of v as `type`, little or big endian.
std::string encode_samples(const Volume& v, SampleType type, bool big_endian);
// Text of the samples, whitespace-separated, exact.
std::string ascii_samples(const Volume& v);

struct NiftiOptions {
  SampleType type = SampleType::float32;
  bool big_endian = false;
  bool gzip = false;
  float slope = 0, inter = 0;
  int qform_code = 0, sform_code = 1;
  int vox_offset = 352;
};
std::string make_nifti(const Volume& v, const NiftiOptions& o);

struct NrrdOptions {
  SampleType type = SampleType::float32;
  bool big_endian = false;
  std::string encoding = "raw";   // raw, gzip, ascii
  bool space_directions = false;  // else "spacings"
  std::string data_file;          // detached when not empty (then returns header only)
};
// Returns {header+attached data} or, when detached, {header} and writes nothing: use
// nrrd_data() for the data file's bytes.
std::string make_nrrd(const Volume& v, const NrrdOptions& o);
std::string nrrd_data(const Volume& v, const NrrdOptions& o);

struct MetaOptions {
  SampleType type = SampleType::float32;
  bool big_endian = false;
  bool compressed = false;
  std::string data_file = "LOCAL";
};
std::string make_metaimage_header(const Volume& v, const MetaOptions& o);
std::string metaimage_data(const Volume& v, const MetaOptions& o);

struct VtiOptions {
  SampleType type = SampleType::float32;
  std::string format = "binary";  // ascii, binary, appended-raw, appended-base64
  bool uint64_header = false;
  bool zlib = false;
  bool big_endian = false;
  std::array<long, 3> extent_start{0, 0, 0};
};
std::string make_vti(const Volume& v, const VtiOptions& o);

// The options that read back a raw file of v's samples as `type` after `header_bytes` bytes.
RawOptions raw_options(const Volume& v, SampleType type, bool big_endian, std::size_t header_bytes);

void expect_same_volume(const Volume& expected, const Volume& actual);

// Expects f() to throw InputError "<path>: ...<needle>..." on one line.
void expect_input_error(const std::function<void()>& f, const std::string& path,
                        const std::string& needle);

}  // namespace tptd::io::test
