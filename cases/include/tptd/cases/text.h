#pragma once
// A cell's values as the generated tables and reports print them (text/number.h's
// format_double_fixed: shortest round-trip digits, fixed notation where that is short).
// Start here: values_text.
#include <string>

#include "tptd/cell.h"

namespace tptd::cases {

// @param[in] c    the eight corner values
// @param[in] sep  the separator between values
// @return  "v0 v1 ... v7", corner 0 first
std::string values_text(const Cell& c, char sep = ' ');
int decimals_of(double v);  // digits after the point in text::format_double_fixed(v); 99 with an
                            // exponent

}  // namespace tptd::cases
