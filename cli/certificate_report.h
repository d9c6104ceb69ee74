#pragma once
// The reports of an exact certificate (verify::Certificate): what `tptd verify` prints.
#include <string>

#include "tptd/verify/certificate.h"

namespace tptd::cli {

// One JSON object (no trailing newline): the cell, scheme, exact case, validity, disagreements,
// the exact critical values and positions, and one object per isovalue interval.
std::string certificate_json(const verify::Certificate& c);

// The human-readable report: a header, validity, the exact saddles, problems and notes, one line
// per interval and the verdict; with_decomposition also lists vertices, tets and decisions first.
std::string certificate_text(const verify::Certificate& c, bool with_decomposition = false);

}  // namespace tptd::cli
