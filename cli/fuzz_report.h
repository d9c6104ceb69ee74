// The text and JSON reports of `tptd fuzz` (cells) and its live status line, from the fuzz
// library's RunSummary. The JSON keys are documented in docs/fuzzing.md.
#pragma once

#include <string>

#include "tptd/fuzz/run.h"

namespace tptd::cli {

// Reports. with_timing = false leaves out every time and rate, so equal inputs give equal bytes.
// @param[in] s            run's result
// @param[in] with_timing  include times and rates
std::string summary_text(const fuzz::RunSummary& s, bool with_timing = true);
std::string summary_json(const fuzz::RunSummary& s, bool with_timing = true);
// The one-line live status.
// @param[in] s        the summary so far (RunOptions::progress's first argument)
// @param[in] elapsed  seconds since the start
std::string progress_line(const fuzz::RunSummary& s, double elapsed);

}  // namespace tptd::cli
