#pragma once
// The one number formatter of tptd's text outputs (JSON, CSV, tables, messages).
// Start here: format_double; format_double_fixed for text that people read.
#include <string>

namespace tptd::text {

// Shortest decimal that reads back to the same double, as std::to_chars writes it: "0.1", "-3",
// "1e-05", "-0", "inf", "nan". Machine-read outputs (JSON, CSV, the CLI) use this.
// @param[in] value  any double, NaN and infinities included
std::string format_double(double value);

// The same digits in fixed notation whenever that takes at most 24 characters ("0.00001" for
// 1e-05), otherwise as format_double. For the generated tables and docs that people read.
// @param[in] value  any double, NaN and infinities included
std::string format_double_fixed(double value);

}  // namespace tptd::text
