#pragma once
// A cell's values as the generated tables and reports print them (text/number.h's
// format_double_fixed: shortest round-trip digits, fixed notation where that is short).
#include <string>

#include "tptd/cell.h"

namespace tptd::cases {

std::string values_text(const Cell& c, char sep = ' ');
int decimals_of(double v);  // digits after the point in text::format_double_fixed(v); 99 with an
                            // exponent

}  // namespace tptd::cases
