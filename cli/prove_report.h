#pragma once
// The reports of `tptd prove`: what cases::prove returns, as the text tables, one JSON object
// (text::JsonWriter) or the Markdown tables of docs/proof.md.
#include <string>

#include "tptd/cases/prove.h"

namespace tptd::cli {

std::string prove_text(const cases::ProveResult& r);
std::string prove_json(const cases::ProveResult& r);
// Markdown tables (per scheme; per configuration) for docs/proof.md.
std::string prove_markdown(const cases::ProveResult& r);

}  // namespace tptd::cli
