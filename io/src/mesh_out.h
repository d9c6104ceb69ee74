#pragma once
// Internal: what every mesh writer encodes with. Out (text and little-endian binary on top of an
// AtomicFile, or at an offset of a RegionFile, through a local buffer), the text and binary
// encoders of one number, and write_blocks (items encoded in fixed blocks on the options' threads,
// written in order, so the bytes do not depend on the thread count; parallel_blocks.h).
#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "parallel_blocks.h"
#include "tptd/io/atomic_file.h"
#include "tptd/io/write_mesh.h"

namespace tptd::io::detail {

class SpoolFile;
class RegionFile;

class Out {
 public:
  // An AtomicFile at `path`, with the options' threads for its large writes and its fsync.
  Out(const std::string& path, const WriteOptions& options);
  // Writes at offsets of `file` from `offset` on (commit() is the RegionFile's, not this one's).
  Out(RegionFile& file, std::uint64_t offset) : region_(&file), pos_(offset) {}
  Out& operator<<(std::string_view s) {
    if (s.size() > kSize - used_) {
      flush();
      if (s.size() > kSize) {
        write_out(s.data(), s.size());
        return *this;
      }
    }
    std::memcpy(buf_ + used_, s.data(), s.size());
    used_ += s.size();
    return *this;
  }
  Out& operator<<(char c) {
    if (used_ == kSize) flush();
    buf_[used_++] = c;
    return *this;
  }
  Out& num(double v) {
    if (kSize - used_ < 32) flush();
    const auto r = std::to_chars(buf_ + used_, buf_ + kSize, v);
    used_ = static_cast<std::size_t>(r.ptr - buf_);
    return *this;
  }
  Out& num(std::uint64_t v) {
    if (kSize - used_ < 24) flush();
    const auto r = std::to_chars(buf_ + used_, buf_ + kSize, v);
    used_ = static_cast<std::size_t>(r.ptr - buf_);
    return *this;
  }
  template <typename T>
  void le(T v) {
    if (kSize - used_ < sizeof(T)) flush();
    unsigned char* b = reinterpret_cast<unsigned char*>(buf_ + used_);
    std::memcpy(b, &v, sizeof(T));
    if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
    used_ += sizeof(T);
  }
  // An encoded block (or any bytes): through the buffer when small, else straight to the file.
  void bytes(const std::string& block) { *this << std::string_view(block); }
  void bytes(const void* data, std::size_t size) {
    *this << std::string_view(static_cast<const char*>(data), size);
  }
  // blocks[0, n) in order, after what is buffered (on the AtomicFile's threads when large).
  void blocks(const std::vector<std::string>& blocks, std::size_t n);
  // The whole content of a spool file, after what is buffered (spool_file.h).
  void spool(SpoolFile& file);
  // The offset in the file of the next byte.
  std::uint64_t offset() const { return pos_ + used_; }
  // RegionFile only: what is buffered written, then the next byte goes at `offset`.
  void flush_and_move_to(std::uint64_t offset);
  void commit() {
    flush();
    file_->commit();
  }

 private:
  void flush() {
    write_out(buf_, used_);
    used_ = 0;
  }
  void write_out(const char* data, std::size_t size);  // at pos_, which it advances
  static constexpr std::size_t kSize = 1 << 16;
  std::optional<AtomicFile> file_;
  RegionFile* region_ = nullptr;
  std::uint64_t pos_ = 0;  // the offset of buf_[0]
  char buf_[kSize];
  std::size_t used_ = 0;
};

inline std::string u(std::uint64_t v) {
  return std::to_string(v);
}

// Items per encoded block (fixed: the output must not depend on the thread count).
constexpr std::uint64_t kBlockItems = 1 << 15;

unsigned thread_count(const WriteOptions& o);

// Text encoding into a block, as Out::num does (shortest round-trip doubles).
inline void append_num(std::string& s, double v) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  s.append(b, r.ptr);
}
inline void append_num(std::string& s, std::uint64_t v) {
  char b[24];
  const auto r = std::to_chars(b, b + sizeof b, v);
  s.append(b, r.ptr);
}
template <typename T>
void append_le(std::string& s, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
  s.append(b, sizeof(T));
}

// Items [0, count) encoded by `encode` in blocks on the options' threads, written to `out` in
// order.
void write_blocks(Out& out, std::uint64_t count, const WriteOptions& o, const EncodeItems& encode);

}  // namespace tptd::io::detail
