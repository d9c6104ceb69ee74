#include "tptd/text/number.h"

#include <charconv>

namespace tptd::text {

std::string format_double(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string format_double_fixed(double value) {
  std::string s = format_double(value);
  if (s.find('e') == std::string::npos) return s;
  char buffer[400];  // fixed notation of the largest finite double has 309 digits
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed);
  if (result.ec == std::errc() && result.ptr - buffer <= 24) return std::string(buffer, result.ptr);
  return s;
}

}  // namespace tptd::text
