#pragma once
// Built-in example cells, at least one per TPTD case and per (s_f, s_b) combination that occurs
// (found by a search over small integer cells). Used by `tptd demo` and by the tests, which
// check each cell's saddle counts by their own independent computation.
#include <span>
#include <string_view>

#include "tptd/cell.h"

namespace tptd {

struct ExampleCell {
  std::string_view name;  // "<case>: <what it shows>", e.g. "ii: 2 face saddles"
  Cell cell;
};

// @return  the cells in a fixed order, in static storage (valid for the whole program)
std::span<const ExampleCell> example_cells();

}  // namespace tptd
