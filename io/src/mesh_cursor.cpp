#include "mesh_cursor.h"

#include "io_internal.h"

namespace tptd::io::detail {

namespace {

bool space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

}  // namespace

void Cursor::skip_space() {
  while (pos_ < data_.size() && space(data_[pos_])) ++pos_;
}

std::string_view Cursor::token() {
  skip_space();
  const std::size_t start = pos_;
  while (pos_ < data_.size() && !space(data_[pos_])) ++pos_;
  return data_.substr(start, pos_ - start);
}

std::string_view Cursor::expect_token(const char* what) {
  const std::string_view t = token();
  if (t.empty()) truncated(std::string("expected ") + what);
  return t;
}

std::string_view Cursor::line() {
  const std::size_t start = pos_;
  std::size_t nl = data_.find('\n', pos_);
  if (nl == std::string_view::npos) nl = data_.size();
  pos_ = std::min(nl + 1, data_.size());
  return trim(data_.substr(start, nl - start));
}

double Cursor::real(const char* what) {
  const std::string_view t = expect_token(what);
  double v;
  if (!parse_double(t, v)) error(std::string("bad ") + what + " " + quote(t));
  return v;
}

long long Cursor::integer(const char* what) {
  const std::string_view t = expect_token(what);
  long long v;
  if (!parse_long(t, v)) error(std::string("bad ") + what + " " + quote(t));
  return v;
}

std::uint64_t Cursor::count(const char* what) {
  const std::string_view t = expect_token(what);
  std::size_t v;
  if (!parse_size(t, v)) error(std::string("bad ") + what + " " + quote(t));
  return v;
}

std::string_view Cursor::bytes(std::size_t n, const char* what) {
  if (n > remaining())
    truncated(std::string(what) + " needs " + std::to_string(n) + " bytes, " +
              std::to_string(remaining()) + " left");
  const std::string_view out = data_.substr(pos_, n);
  pos_ += n;
  return out;
}

void Cursor::truncated(const std::string& what) const {
  fail(path_, "truncated " + format_ + " data: " + what);
}

void Cursor::error(const std::string& problem) const {
  fail(path_, format_ + " " + problem);
}

void Cursor::check_room(std::uint64_t needed, std::uint64_t unit, const std::string& what,
                        std::uint64_t slack) const {
  std::uint64_t bytes;
  const std::uint64_t room = remaining() + slack;
  if (__builtin_mul_overflow(needed, unit, &bytes) || bytes > room)
    truncated(what + ": " + std::to_string(needed) + " promised, the " +
              std::to_string(remaining()) + " bytes left hold at most " +
              std::to_string(unit ? room / unit : 0));
}

}  // namespace tptd::io::detail
