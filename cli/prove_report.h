#pragma once
// The reports of `tptd prove`: what cases::prove returns, as the text tables, one JSON object
// (text::JsonWriter) or the Markdown tables of docs/proof.md.
#include <string>
#include <vector>

#include "tptd/cases/prove.h"
#include "tptd/fuzz/reference_grids.h"

namespace tptd::cli {

std::string prove_text(const cases::ProveResult& r);
std::string prove_json(const cases::ProveResult& r);
// Markdown tables (per scheme; per configuration) for docs/proof.md.
std::string prove_markdown(const cases::ProveResult& r);

// Per failure of a result (same order): the lines the reports list under it (the certificate's
// failing rows, or what the STD / CTD check found where). A result read back from --json
// (prove_merge.h) has no rows; its lines come from the JSON instead.
using FailureLines = std::vector<std::vector<std::string>>;
FailureLines prove_failure_lines(const cases::ProveResult& r);
std::string prove_text(const cases::ProveResult& r, const FailureLines& lines);
std::string prove_json(const cases::ProveResult& r, const FailureLines& lines);
std::string prove_markdown(const cases::ProveResult& r, const FailureLines& lines);

// `tptd prove --random-grids N`: the validation against the brute-force reference
// (fuzz/reference_grids.h). The table (text, or Markdown) printed after the proof run's report,
// and the JSON report with a "random_grids" object, whose exit_status is also 1 when a grid
// disagrees or is undecided (random_grids_exit_status).
std::string random_grids_table(const fuzz::RandomGridsValidation& v, bool markdown);
std::string prove_json(const cases::ProveResult& r, const fuzz::RandomGridsValidation& grids);
int random_grids_exit_status(const cases::ProveResult& r, const fuzz::RandomGridsValidation& v);

}  // namespace tptd::cli
