#pragma once
// Shared helpers of the volume readers (not installed): byte sources (memory, zlib/gzip),
// sample decoding, header-text parsing, and the final validation of a Volume.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <zlib.h>

#include "tptd/io/errors.h"
#include "tptd/io/read_volume.h"
#include "tptd/volume.h"

namespace tptd::io::detail {

// Throws InputError("<path>: <problem>"). The problem is made one line.
[[noreturn]] void fail(const std::string& path, const std::string& problem);
// A short printable rendering of text taken from a file, for error messages.
std::string quote(std::string_view text);

// The whole file; InputError if it cannot be opened or read.
// Errors name `label` (default: the path), e.g. "<header>: data file '<path>'".
std::string read_file(const std::string& path, const std::string& label = {});
// The label for errors about a detached data file of `header`.
std::string data_file_label(const std::string& header, const std::string& data_path);
std::string directory_of(const std::string& path);  // "" or ends with '/'
std::string join_path(const std::string& dir, const std::string& name);
// copy_file_range failed with `error` because it cannot copy between these two files (another
// file system, no kernel support, ...): the caller copies through a buffer instead.
bool copy_file_range_unsupported(int error);

class ByteSource {
 public:
  virtual ~ByteSource() = default;
  // Up to n bytes; fewer only when the data ends.
  virtual std::size_t read(char* out, std::size_t n) = 0;
  // Skips n bytes; returns the number skipped.
  std::size_t skip(std::size_t n);
  // An upper bound on the bytes this source can still produce.
  virtual std::size_t max_remaining() const = 0;
  // Whether max_remaining() is exact (then a sample array can be allocated up front).
  virtual bool exact() const { return false; }
};

class MemorySource : public ByteSource {
 public:
  MemorySource(const char* data, std::size_t size) : data_(data), size_(size) {}
  std::size_t read(char* out, std::size_t n) override;
  std::size_t max_remaining() const override { return size_ - pos_; }
  bool exact() const override { return true; }

 private:
  const char* data_;
  std::size_t size_, pos_ = 0;
};

// zlib or gzip (detected from the stream header; concatenated gzip members are followed),
// inflating `compressed` a buffer at a time.
class InflateSource : public ByteSource {
 public:
  InflateSource(std::unique_ptr<ByteSource> compressed, std::string path);
  InflateSource(const char* data, std::size_t size, std::string path);  // of bytes in memory
  ~InflateSource() override;
  InflateSource(const InflateSource&) = delete;
  InflateSource& operator=(const InflateSource&) = delete;
  std::size_t read(char* out, std::size_t n) override;
  std::size_t max_remaining() const override;

 private:
  // Moves the unread input to the front of the buffer and reads more after it.
  void refill();

  z_stream z_{};
  std::unique_ptr<ByteSource> in_;
  std::vector<char> buffer_;
  std::string path_;
  bool input_ended_ = false;
  bool done_ = false;
};

// Inflates exactly `size` bytes (zlib or gzip); InputError when the stream is shorter or corrupt.
std::string inflate_exactly(const char* data, std::size_t size, std::size_t out_size,
                            const std::string& path, const char* what);

// Decodes base64, ignoring whitespace; padding may occur at the end of any 4-character group, so
// concatenated separately-padded encodings decode as one. Stops at the first other character.
std::string base64_decode(std::string_view text, const std::string& path);

// Number of samples of `dims`, checked: every dim >= 1, no overflow, at most kMaxSamples.
std::size_t checked_sample_count(const std::array<std::size_t, 3>& dims, const std::string& path);
// count * size, checked against overflow.
std::size_t checked_bytes(std::size_t count, std::size_t size, const std::string& path);

// deflate's largest expansion (about 1032:1) with a margin: an upper bound on the bytes that
// `compressed_bytes` of zlib/gzip data can inflate to.
std::size_t inflated_bound(std::size_t compressed_bytes);
// InputError "truncated data: <n> samples need <bytes> bytes, the file has at most <available>"
// unless n samples of `type` fit in `available` bytes.
void check_samples_fit(std::size_t n, SampleType type, std::size_t available,
                       const std::string& path);
// InputError "truncated data: expected <expected> bytes of samples, got <got>".
[[noreturn]] void fail_short_samples(const std::string& path, std::size_t expected,
                                     std::size_t got);
// Converts `count` stored samples of `type` at `in` to double into `out`; InputError "sample <i>
// is NaN|infinite" with i counted from `first` (the index of in's first sample in the volume).
void convert_samples(const char* in, std::size_t count, SampleType type, bool big_endian,
                     std::size_t first, const std::string& path, double* out);
// Reads n samples of `type` from `source` and converts them to double; InputError if the data
// ends early ("truncated") or a sample is NaN/Inf.
std::vector<double> decode_samples(ByteSource& source, SampleType type, bool big_endian,
                                   std::size_t n, const std::string& path);
// decode_samples keeping the samples in `type` (only the byte order is fixed); the same errors.
Samples decode_stored_samples(ByteSource& source, SampleType type, bool big_endian, std::size_t n,
                              const std::string& path);
// n whitespace-separated numbers from text (NRRD/VTK ascii).
std::vector<double> decode_ascii_samples(std::string_view text, std::size_t n,
                                         const std::string& path);

// InputError unless every spacing is finite and > 0 and every origin coordinate finite.
void check_geometry(const std::array<double, 3>& spacing, const std::array<double, 3>& origin,
                    const std::string& path);
// Checks spacing (finite, > 0), origin (finite) and sizes, and assembles the Volume.
Volume make_volume(const std::array<std::size_t, 3>& dims, const std::array<double, 3>& spacing,
                   const std::array<double, 3>& origin, Samples values, const std::string& path);

// Reduces an N-D size list to 3-D: N in 1..max, axes past the third must be 1.
std::array<std::size_t, 3> to_3d_dims(const std::vector<std::size_t>& sizes,
                                      const std::string& path, const char* field);

// Text helpers.
std::string_view trim(std::string_view s);
std::string lower(std::string_view s);
std::vector<std::string_view> split_ws(std::string_view s);
bool parse_double(std::string_view s, double& out);     // whole token, finite or not
bool parse_size(std::string_view s, std::size_t& out);  // whole token, non-negative integer
// parse_size for a size field: InputError "<what> 'x' overflows size_t" or "bad <what> 'x'".
std::size_t parse_size_field(std::string_view s, const std::string& path, const std::string& what);
bool parse_long(std::string_view s, long long& out);  // whole token, signed integer
bool ends_with_ci(std::string_view s, std::string_view suffix);

}  // namespace tptd::io::detail
