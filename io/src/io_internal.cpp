#include "io_internal.h"

#include <cerrno>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "input_file.h"

namespace tptd::io::detail {

std::string quote(std::string_view text) {
  std::string out = "'";
  const std::size_t limit = 240;
  for (std::size_t i = 0; i < text.size() && i < limit; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 32 && c < 127) {
      out += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (text.size() > limit) out += "...";
  out += "'";
  return out;
}

void fail(const std::string& path, const std::string& problem) {
  std::string message = path + ": " + problem;
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  throw InputError(message);
}

std::string data_file_label(const std::string& header, const std::string& data_path) {
  return header + ": data file " + quote(data_path);
}

std::string read_file(const std::string& path, const std::string& label) {
  const InputFile file(path, label);
  return file.read_string(0, file.size());
}

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string join_path(const std::string& dir, const std::string& name) {
  if (!name.empty() && name[0] == '/') return name;
  return dir + name;
}

std::size_t ByteSource::skip(std::size_t n) {
  char buffer[65536];
  std::size_t done = 0;
  while (done < n) {
    const std::size_t got = read(buffer, std::min(n - done, sizeof buffer));
    if (got == 0) break;
    done += got;
  }
  return done;
}

std::size_t MemorySource::read(char* out, std::size_t n) {
  const std::size_t got = std::min(n, size_ - pos_);
  if (got) std::memcpy(out, data_ + pos_, got);
  pos_ += got;
  return got;
}

InflateSource::InflateSource(std::unique_ptr<ByteSource> compressed, std::string path)
    : in_(std::move(compressed)), path_(std::move(path)) {
  // a small input (a VTK block) needs no more buffer than its size
  const std::size_t kBuffer = std::size_t{1} << 18;
  buffer_.resize(in_->exact() ? std::clamp<std::size_t>(in_->max_remaining(), 2, kBuffer)
                              : kBuffer);
  if (inflateInit2(&z_, 15 + 32) != Z_OK) fail(path_, "zlib initialisation failed");
  z_.next_in = reinterpret_cast<Bytef*>(buffer_.data());
}

InflateSource::InflateSource(const char* data, std::size_t size, std::string path)
    : InflateSource(std::make_unique<MemorySource>(data, size), std::move(path)) {}

InflateSource::~InflateSource() {
  inflateEnd(&z_);
}

std::size_t inflated_bound(std::size_t compressed_bytes) {
  if (compressed_bytes > std::numeric_limits<std::size_t>::max() / 1100)
    return std::numeric_limits<std::size_t>::max();
  return compressed_bytes * 1100 + 65536;
}

std::size_t InflateSource::max_remaining() const {
  if (done_) return 0;
  return inflated_bound(in_->max_remaining() + z_.avail_in);
}

void InflateSource::refill() {
  const std::size_t kept = z_.avail_in;
  std::memmove(buffer_.data(), z_.next_in, kept);
  const std::size_t want = buffer_.size() - kept;
  const std::size_t got = input_ended_ ? 0 : in_->read(buffer_.data() + kept, want);
  if (got < want) input_ended_ = true;  // a source gives fewer bytes only when it ends
  z_.next_in = reinterpret_cast<Bytef*>(buffer_.data());
  z_.avail_in = static_cast<uInt>(kept + got);
}

std::size_t InflateSource::read(char* out, std::size_t n) {
  std::size_t produced = 0;
  const std::size_t kChunk = std::size_t{1} << 30;
  while (produced < n && !done_) {
    if (z_.avail_in == 0) refill();
    const std::size_t want = std::min(n - produced, kChunk);
    z_.next_out = reinterpret_cast<Bytef*>(out + produced);
    z_.avail_out = static_cast<uInt>(want);
    const int rc = inflate(&z_, Z_NO_FLUSH);
    produced += want - z_.avail_out;
    if (rc == Z_STREAM_END) {
      // another gzip member?
      if (z_.avail_in < 2 && !input_ended_) refill();
      const unsigned char* next = z_.avail_in >= 2 ? z_.next_in : nullptr;
      if (next && next[0] == 0x1f && next[1] == 0x8b) {
        inflateReset(&z_);
      } else {
        done_ = true;
      }
    } else if (rc == Z_BUF_ERROR) {
      if (z_.avail_in == 0 && input_ended_)
        done_ = true;  // input ended: truncated stream
      else
        fail(path_, "corrupt compressed data (zlib made no progress)");
    } else if (rc != Z_OK) {
      fail(path_,
           std::string("corrupt compressed data (zlib: ") + (z_.msg ? z_.msg : "error") + ")");
    } else if (z_.avail_in == 0 && input_ended_ && z_.avail_out != 0) {
      done_ = true;  // no more input and inflate made what it could: truncated
    }
  }
  return produced;
}

std::string inflate_exactly(const char* data, std::size_t size, std::size_t out_size,
                            const std::string& path, const char* what) {
  InflateSource source(data, size, path);
  if (out_size > source.max_remaining())
    fail(path, std::string(what) + ": compressed data too short for " + std::to_string(out_size) +
                   " bytes");
  std::string out(out_size, '\0');
  const std::size_t got = source.read(out.data(), out_size);
  if (got != out_size)
    fail(path, std::string("truncated ") + what + ": expected " + std::to_string(out_size) +
                   " bytes after decompression, got " + std::to_string(got));
  return out;
}

std::string base64_decode(std::string_view text, const std::string& path) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    if (c == '=') return 64;
    return -1;
  };
  std::string out;
  out.reserve(text.size() / 4 * 3);
  int group[4];
  int count = 0;
  for (char c : text) {
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    const int v = value(c);
    if (v < 0) break;
    group[count++] = v;
    if (count == 4) {
      if (group[0] == 64 || group[1] == 64 || (group[2] == 64 && group[3] != 64))
        fail(path, "malformed base64 data");
      const unsigned bits = (unsigned(group[0]) << 18) | (unsigned(group[1]) << 12) |
                            (unsigned(group[2] & 63) << 6) | unsigned(group[3] & 63);
      out += static_cast<char>(bits >> 16);
      if (group[2] != 64) out += static_cast<char>((bits >> 8) & 255);
      if (group[3] != 64) out += static_cast<char>(bits & 255);
      count = 0;
    }
  }
  if (count != 0) fail(path, "malformed base64 data (length not a multiple of 4)");
  return out;
}

std::size_t checked_sample_count(const std::array<std::size_t, 3>& dims, const std::string& path) {
  std::size_t n = 1;
  for (int a = 0; a < 3; ++a) {
    if (dims[a] == 0) fail(path, "dimension " + std::to_string(a) + " has size 0");
    if (__builtin_mul_overflow(n, dims[a], &n))
      fail(path, "sizes " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                     std::to_string(dims[2]) + " overflow");
  }
  if (n > kMaxSamples)
    fail(path, "sizes " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                   std::to_string(dims[2]) + " exceed the limit of 2^34 samples");
  return n;
}

std::size_t checked_bytes(std::size_t count, std::size_t size, const std::string& path) {
  std::size_t bytes;
  if (__builtin_mul_overflow(count, size, &bytes)) fail(path, "data size overflows");
  return bytes;
}

namespace {

template <typename T>
void convert(const char* in, std::size_t count, bool swap, double* out) {
  for (std::size_t i = 0; i < count; ++i) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, in + i * sizeof(T), sizeof(T));
    if (swap) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    out[i] = static_cast<double>(v);
  }
}

void check_finite(const double* v, std::size_t count, std::size_t first, const std::string& path) {
  for (std::size_t i = 0; i < count; ++i)
    if (!std::isfinite(v[i]))
      fail(path, std::string("sample ") + std::to_string(first + i) + " is " +
                     (std::isnan(v[i]) ? "NaN" : "infinite"));
}

}  // namespace

void fail_short_samples(const std::string& path, std::size_t expected, std::size_t got) {
  fail(path, "truncated data: expected " + std::to_string(expected) + " bytes of samples, got " +
                 std::to_string(got));
}

void check_samples_fit(std::size_t n, SampleType type, std::size_t available,
                       const std::string& path) {
  const std::size_t total = checked_bytes(n, sample_type_size(type), path);
  if (total > available)
    fail(path, "truncated data: " + std::to_string(n) + " samples need " + std::to_string(total) +
                   " bytes, the file has at most " + std::to_string(available));
}

void convert_samples(const char* in, std::size_t count, SampleType type, bool big_endian,
                     std::size_t first, const std::string& path, double* out) {
  const bool swap = big_endian != (std::endian::native == std::endian::big);
  switch (type) {
    case SampleType::uint8:
      convert<std::uint8_t>(in, count, swap, out);
      break;
    case SampleType::int8:
      convert<std::int8_t>(in, count, swap, out);
      break;
    case SampleType::int16:
      convert<std::int16_t>(in, count, swap, out);
      break;
    case SampleType::uint16:
      convert<std::uint16_t>(in, count, swap, out);
      break;
    case SampleType::int32:
      convert<std::int32_t>(in, count, swap, out);
      break;
    case SampleType::uint32:
      convert<std::uint32_t>(in, count, swap, out);
      break;
    case SampleType::float32:
      convert<float>(in, count, swap, out);
      check_finite(out, count, first, path);
      break;
    case SampleType::float64:
      convert<double>(in, count, swap, out);
      check_finite(out, count, first, path);
      break;
  }
}

namespace {

// The chunked read both decoders share: n samples of `size` bytes read 1 MiB at a time into
// `values` (element type Out), each chunk handed to convert(bytes, count, first, out). Reserves
// address space first (pages are touched as samples are decoded, so a lying header of compressed
// data costs nothing real); if even that fails, grows with the data for compressed sources.
template <typename Out, typename Convert>
std::vector<Out> decode_chunks(ByteSource& source, std::size_t size, std::size_t n,
                               const std::string& path, Convert convert) {
  const std::size_t total = n * size;
  std::vector<Out> values;
  const std::size_t per_chunk = (std::size_t{1} << 20) / size;
  try {
    values.reserve(n);
  } catch (const std::bad_alloc&) {
    if (source.exact()) fail(path, "out of memory for " + std::to_string(n) + " samples");
    try {
      values.reserve(std::min(n, std::size_t{1} << 24));
    } catch (const std::bad_alloc&) {
      fail(path, "out of memory for " + std::to_string(n) + " samples");
    }
  }
  std::vector<char> buffer(per_chunk * size);
  std::size_t done = 0;
  while (done < n) {
    const std::size_t count = std::min(per_chunk, n - done);
    const std::size_t got = source.read(buffer.data(), count * size);
    if (got != count * size) fail_short_samples(path, total, done * size + got);
    try {
      values.resize(done + count);
    } catch (const std::bad_alloc&) {
      fail(path, "out of memory for " + std::to_string(n) + " samples");
    }
    convert(buffer.data(), count, done, values.data() + done);
    done += count;
  }
  return values;
}

// decode_samples keeping the stored type T: the same checks and errors, no conversion.
template <typename T>
std::vector<T> decode_as(ByteSource& source, bool swap, std::size_t n, const std::string& path) {
  constexpr std::size_t size = sizeof(T);
  return decode_chunks<T>(
      source, size, n, path, [&](char* bytes, std::size_t count, std::size_t first, T* out) {
        if (swap && size > 1)
          for (std::size_t i = 0; i < count; ++i)
            std::reverse(bytes + i * size, bytes + (i + 1) * size);
        std::memcpy(out, bytes, count * size);
        if constexpr (std::is_floating_point_v<T>) {
          for (std::size_t i = 0; i < count; ++i)
            if (!std::isfinite(out[i]))
              fail(path, std::string("sample ") + std::to_string(first + i) + " is " +
                             (std::isnan(out[i]) ? "NaN" : "infinite"));
        }
      });
}

}  // namespace

std::vector<double> decode_samples(ByteSource& source, SampleType type, bool big_endian,
                                   std::size_t n, const std::string& path) {
  check_samples_fit(n, type, source.max_remaining(), path);
  return decode_chunks<double>(
      source, sample_type_size(type), n, path,
      [&](const char* bytes, std::size_t count, std::size_t first, double* out) {
        convert_samples(bytes, count, type, big_endian, first, path, out);
      });
}

Samples decode_stored_samples(ByteSource& source, SampleType type, bool big_endian, std::size_t n,
                              const std::string& path) {
  check_samples_fit(n, type, source.max_remaining(), path);
  const bool swap = big_endian != (std::endian::native == std::endian::big);
  switch (type) {
    case SampleType::uint8:
      return Samples(decode_as<std::uint8_t>(source, swap, n, path));
    case SampleType::int8:
      return Samples(decode_as<std::int8_t>(source, swap, n, path));
    case SampleType::int16:
      return Samples(decode_as<std::int16_t>(source, swap, n, path));
    case SampleType::uint16:
      return Samples(decode_as<std::uint16_t>(source, swap, n, path));
    case SampleType::int32:
      return Samples(decode_as<std::int32_t>(source, swap, n, path));
    case SampleType::uint32:
      return Samples(decode_as<std::uint32_t>(source, swap, n, path));
    case SampleType::float32:
      return Samples(decode_as<float>(source, swap, n, path));
    case SampleType::float64:
      return Samples(decode_as<double>(source, swap, n, path));
  }
  fail(path, "internal error: unknown sample type");
}

std::vector<double> decode_ascii_samples(std::string_view text, std::size_t n,
                                         const std::string& path) {
  std::vector<double> values;
  if (n > text.size() / 2 + 1)
    fail(path, "truncated data: " + std::to_string(n) + " ascii samples cannot fit in " +
                   std::to_string(text.size()) + " characters");
  values.reserve(n);
  std::size_t i = 0;
  while (values.size() < n) {
    while (i < text.size() && std::strchr(" \t\r\n,", text[i]) && text[i] != '\0') ++i;
    if (i >= text.size())
      fail(path, "truncated data: expected " + std::to_string(n) + " ascii samples, got " +
                     std::to_string(values.size()));
    std::size_t j = i;
    while (j < text.size() && !std::strchr(" \t\r\n,", text[j])) ++j;
    double v;
    if (!parse_double(text.substr(i, j - i), v))
      fail(path, "malformed ascii sample " + quote(text.substr(i, j - i)));
    if (!std::isfinite(v))
      fail(path, "sample " + std::to_string(values.size()) + " is " +
                     (std::isnan(v) ? "NaN" : "infinite"));
    values.push_back(v);
    i = j;
  }
  return values;
}

void check_geometry(const std::array<double, 3>& spacing, const std::array<double, 3>& origin,
                    const std::string& path) {
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(spacing[a]) || spacing[a] <= 0)
      fail(path, "spacing along axis " + std::to_string(a) + " must be finite and > 0, got " +
                     std::to_string(spacing[a]));
    if (!std::isfinite(origin[a]))
      fail(path, "origin along axis " + std::to_string(a) + " is not finite");
  }
}

Volume make_volume(const std::array<std::size_t, 3>& dims, const std::array<double, 3>& spacing,
                   const std::array<double, 3>& origin, Samples values, const std::string& path) {
  const std::size_t n = checked_sample_count(dims, path);
  check_geometry(spacing, origin, path);
  if (values.size() != n) fail(path, "internal error: sample count mismatch");
  Volume v;
  v.dims = dims;
  v.spacing = spacing;
  v.origin = origin;
  v.values = std::move(values);
  return v;
}

std::array<std::size_t, 3> to_3d_dims(const std::vector<std::size_t>& sizes,
                                      const std::string& path, const char* field) {
  if (sizes.empty()) fail(path, std::string("'") + field + "' is empty");
  std::array<std::size_t, 3> dims{1, 1, 1};
  for (std::size_t a = 0; a < sizes.size(); ++a) {
    if (sizes[a] == 0) fail(path, std::string("'") + field + "' has a size 0");
    if (a < 3) {
      dims[a] = sizes[a];
    } else if (sizes[a] != 1) {
      fail(path, "only 3-D scalar volumes are supported, '" + std::string(field) + "' has " +
                     std::to_string(sizes.size()) + " axes with axis " + std::to_string(a) +
                     " of size " + std::to_string(sizes[a]));
    }
  }
  return dims;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() &&
         (s.front() == ' ' || s.front() == '\t' || s.front() == '\r' || s.front() == '\n'))
    s.remove_prefix(1);
  while (!s.empty() &&
         (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '\n'))
    s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

std::vector<std::string_view> split_ws(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r' || s[i] == '\n')) ++i;
    std::size_t j = i;
    while (j < s.size() && !(s[j] == ' ' || s[j] == '\t' || s[j] == '\r' || s[j] == '\n')) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

bool parse_double(std::string_view s, double& out) {
  if (s.empty()) return false;
  if (s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if (ec == std::errc::result_out_of_range) {
    // overflow to +-inf or underflow to 0: let the caller's finiteness checks decide
    const std::string tmp(s);
    out = std::strtod(tmp.c_str(), nullptr);
    return true;
  }
  return ec == std::errc() && p == s.data() + s.size();
}

bool parse_size(std::string_view s, std::size_t& out) {
  if (s.empty()) return false;
  if (s.front() == '+') s.remove_prefix(1);
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

std::size_t parse_size_field(std::string_view s, const std::string& path, const std::string& what) {
  std::size_t v;
  if (parse_size(s, v)) return v;
  const bool digits =
      !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  fail(path,
       (digits ? what + " " + quote(s) + " overflows size_t" : "bad " + what + " " + quote(s)));
}

bool parse_long(std::string_view s, long long& out) {
  if (s.empty()) return false;
  if (s.front() == '+') s.remove_prefix(1);
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

bool ends_with_ci(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && lower(s.substr(s.size() - suffix.size())) == lower(suffix);
}

bool copy_file_range_unsupported(int error) {
  return error == EXDEV || error == ENOSYS || error == EINVAL || error == EOPNOTSUPP ||
         error == EBADF;
}

}  // namespace tptd::io::detail
