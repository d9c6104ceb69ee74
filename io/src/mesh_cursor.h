#pragma once
// A read position in a whole file (not installed), for the mesh readers: whitespace-separated
// tokens and lines for the text formats, fixed-size binary values of either byte order for the
// binary ones. Every read past the end is an InputError "truncated ...".
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace tptd::io::detail {

class Cursor {
 public:
  Cursor(std::string_view data, const std::string& path, std::string format)
      : data_(data), path_(path), format_(std::move(format)) {}

  std::size_t pos() const { return pos_; }
  void seek(std::size_t pos) { pos_ = std::min(pos, data_.size()); }
  std::size_t remaining() const { return data_.size() - pos_; }
  std::string_view data() const { return data_; }
  const std::string& path() const { return path_; }

  // Skips spaces, tabs, CR and LF.
  void skip_space();
  // The next whitespace-separated token, or "" at the end.
  std::string_view token();
  // The next token; InputError "truncated <format> data: expected <what>" at the end.
  std::string_view expect_token(const char* what);
  // The rest of the current line without its end (LF or CRLF), trimmed; the cursor moves past
  // the LF. "" at the end (check at_end() to tell an empty line from the end).
  std::string_view line();
  bool at_end() const { return pos_ >= data_.size(); }

  // Next token as a number; InputError naming `what` if missing or malformed. real() accepts
  // any finite or infinite double (the caller checks finiteness where it matters); integer()
  // a signed integer of up to 64 bits.
  double real(const char* what);
  long long integer(const char* what);
  // integer() that must be >= 0.
  std::uint64_t count(const char* what);

  // n raw bytes; InputError "truncated" if fewer remain.
  std::string_view bytes(std::size_t n, const char* what);
  template <typename T>
  T binary(bool big_endian, const char* what) {
    const std::string_view b = bytes(sizeof(T), what);
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, b.data(), sizeof(T));
    if (big_endian != (std::endian::native == std::endian::big)) std::reverse(raw, raw + sizeof(T));
    T v;
    std::memcpy(&v, raw, sizeof(T));
    return v;
  }

  // InputError "<path>: truncated <format> data: <what>".
  [[noreturn]] void truncated(const std::string& what) const;
  // InputError "<path>: <format> <problem>" (the format's name first, e.g. "PLY ...").
  [[noreturn]] void error(const std::string& problem) const;
  // InputError unless `needed` units of at least `unit` bytes each can still be present
  // ("<what>: the header promises N, the file has room for at most M"); call before allocating
  // from a count taken from the file. `slack` bytes more are allowed (a text file's last number
  // needs no separator after it).
  void check_room(std::uint64_t needed, std::uint64_t unit, const std::string& what,
                  std::uint64_t slack = 0) const;
  // The test of check_room alone (for loops, where building the message each time would cost).
  bool has_room(std::uint64_t needed, std::uint64_t unit, std::uint64_t slack = 0) const {
    std::uint64_t bytes;
    return !__builtin_mul_overflow(needed, unit, &bytes) && bytes <= remaining() + slack;
  }

 private:
  std::string_view data_;
  const std::string& path_;
  std::string format_;
  std::size_t pos_ = 0;
};

}  // namespace tptd::io::detail
