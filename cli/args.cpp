#include "args.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

namespace tptd::cli {

double parse_finite_double(std::string_view text, std::string_view what) {
  double value = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (!text.empty() && *first == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc() || ptr != last) {
    throw UsageError(std::string(what) + ": not a number: '" + std::string(text) + "'");
  }
  if (!std::isfinite(value)) {
    throw UsageError(std::string(what) + ": must be finite, got '" + std::string(text) + "'");
  }
  return value;
}

long parse_count(std::string_view text, std::string_view what) {
  const double v = parse_finite_double(text, what);
  if (v < 0 || v >= 0x1p63 || v != double(long(v)))
    throw UsageError(std::string(what) + ": expected a non-negative integer");
  return long(v);
}

bool is_help(std::string_view arg) {
  return arg == "-h" || arg == "--help";
}

const std::string& option_value(const std::vector<std::string>& args, std::size_t& i,
                                std::string_view what) {
  if (i + 1 >= args.size()) throw UsageError(std::string(what) + " needs a value");
  return args[++i];
}

bool has_extension(std::string_view path, std::string_view ext) {
  if (path.size() < ext.size()) return false;
  const std::string_view tail = path.substr(path.size() - ext.size());
  for (std::size_t i = 0; i < ext.size(); ++i) {
    char c = tail[i];
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    if (c != ext[i]) return false;
  }
  return true;
}

std::vector<std::string> split_commas_list(const std::string& text) {
  std::vector<std::string> out;
  std::size_t p = 0;
  while (p <= text.size()) {
    const std::size_t q = std::min(text.find(',', p), text.size());
    out.push_back(text.substr(p, q - p));
    p = q + 1;
  }
  return out;
}

}  // namespace tptd::cli
