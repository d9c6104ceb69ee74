#include "tptd/cases/text.h"

#include "tptd/text/number.h"

namespace tptd::cases {

std::string values_text(const Cell& c, char sep) {
  std::string s;
  for (int k = 0; k < 8; ++k) {
    if (k) s += sep;
    s += text::format_double_fixed(c.values[k]);
  }
  return s;
}

int decimals_of(double v) {
  const std::string s = text::format_double_fixed(v);
  const auto dot = s.find('.');
  if (s.find('e') != std::string::npos) return 99;
  return dot == std::string::npos ? 0 : int(s.size() - dot - 1);
}

}  // namespace tptd::cases
