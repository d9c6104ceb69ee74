#pragma once
// CSV fields (RFC 4180 quoting).
// Start here: csv_field; numbers go through format_double (number.h) first.
#include <string>
#include <string_view>

namespace tptd::text {

// `field` as it is, or in double quotes (inner quotes doubled) when it holds a comma, a quote or a
// newline (\n; a lone \r is not quoted).
// @param[in] field  any text
// @return  the field ready to be joined with commas
std::string csv_field(std::string_view field);

}  // namespace tptd::text
