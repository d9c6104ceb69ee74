#pragma once
// CSV fields (RFC 4180 quoting).
#include <string>
#include <string_view>

namespace tptd::text {

// `field` as it is, or in double quotes (inner quotes doubled) when it holds a comma, a quote or a
// newline.
std::string csv_field(std::string_view field);

}  // namespace tptd::text
