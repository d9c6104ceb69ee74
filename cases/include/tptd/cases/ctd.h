#pragma once
// CTD catalogue entries (paper section 5.2, "Efficient Tetrahedrization ... Combining STD and
// TPTD"): one cell per CTD per-cell choice, and two-cell blocks where a TPTD cell meets an STD cell
// and the STD cell's face is split only because its TPTD neighbour splits it (the pyramid fix).
// Found by `tptd cases search-ctd` and compiled in from src/generated/ctd_cells.inc (never edited
// by hand).
//
// Block layout: a 3x2x2 sample volume, values[i + 3 (j + 2 k)] at (i, j, k); cell A is x in [0, 1],
// cell B is x in [1, 2]; they share the face x = 1 (face 1 of A, face 0 of B). The search puts the
// TPTD cell (both boundary isosurfaces) in A and the STD cell (one) in B.
//
// Start here: ctd_entries(), and check_block / ctd_cell_check, which `tptd prove` runs on them.
#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "tptd/cases/cell_checks.h"
#include "tptd/cases/homology.h"
#include "tptd/cell.h"
#include "tptd/verify/topology.h"

namespace tptd::cases {

struct CtdEntry {
  const char* id;
  const char* kind;   // "ctd" (one cell: values[0..7] are its corners) or "ctd_block" (12 samples)
  const char* label;  // "tptd ii", "std(alpha) iii", "6fold"; blocks "tptd ii | std(beta) ii"
  std::array<double, 12> values;
  double alpha, beta;  // the interval V(alpha, beta)
};

// @return  the generated entries (static storage): one-cell entries, then blocks
std::span<const CtdEntry> ctd_entries();

Cell ctd_entry_cell(const CtdEntry& e);  // kind "ctd": the cell
// Cell 0 (A, x in [0, 1]) or 1 (B, x in [1, 2]) of a block.
// @param[in] values  the 12 block samples (layout above)
// @param[in] which   0 or 1 (not checked)
Cell block_cell(const std::array<double, 12>& values, int which);

// The CTD per-cell choice for V(alpha, beta) and, for STD cells, the STD case it takes (on its own,
// without forced faces): "tptd <case>", "std(alpha) <case>", "std(beta) <case>", "6fold";
// "tptd (throws)" when decompose_tptd throws.
// @param[in] cell         the eight corner values, finite (not checked)
// @param[in] alpha, beta  the interval
std::string ctd_choice(const Cell& cell, double alpha, double beta);

// One-cell entry check (as `tptd prove` runs it): ctd_check (cell_checks.h) on the intervals whose
// exact isovalues are alpha and beta; undecided or error when there are no such intervals.
// @param[in] cell         the eight corner values
// @param[in] alpha, beta  exact isovalues of two different intervals of the cell
// @return  undecided for a degenerate cell or a threshold too near a critical value; error when
//          alpha, beta are not such isovalues; else ctd_check's outcome
// @throws std::invalid_argument  for a NaN or infinite value (analyze_exact)
CheckResult ctd_cell_check(const Cell& cell, double alpha, double beta);

struct BlockCheck {
  std::string labels[2];   // per cell: the case the volume code used ("tptd ii", "std iii", ...)
  long pyramid_fixes = 0;  // faces forced (the shared face: 1)
  long tets = 0;
  bool conforming =
      false;  // every triangle in <= 2 tets; single ones on the block's boundary or a cap
  std::string per_cell[2];  // "" or why the cell's own interval-volume tets have the wrong Betti
  std::string oracle[2];    // "" or why the oracle does not certify the cell's decomposition
                            // (A: TPTD certificate; B: STD at its isovalue with the forced face)
  MeshBetti pl;             // the glued block's interval-volume tets
  verify::Betti trilinear;  // the trilinear block V: U+(alpha), U-(beta) glued over the face
  int chi_trilinear = 0, b2_trilinear = 0;  // cross-check: by Mayer-Vietoris over F (ctd.cpp)
  bool trilinear_derived = false;
  std::string problem;     // everything wrong, "" when the block passes
  bool applicable = true;  // false: a cell is degenerate or a threshold is (near) one of its
                           // critical values, so the exact check does not apply
};
// @param[in] values       the 12 block samples (layout above)
// @param[in] alpha, beta  the interval
// @return  the findings; `problem` "" when the block passes (a throw of the volume code is
//          reported there too)
BlockCheck check_block(const std::array<double, 12>& values, double alpha, double beta);

// The search: integer cells / blocks in [-9, 9], thresholds at the exact isovalues of the cell's
// (A's) intervals; the simplest representative per label. Returns the source of ctd_cells.inc.
// @param[in] seed      the random stream
// @param[in] budget    how many random cells (and blocks) each part of the search draws
// @param[in] progress  null, or called with one line of progress text at a time
std::string search_ctd(std::uint64_t seed, long budget,
                       const std::function<void(const std::string&)>& progress);

// Generated files: cases/tables/ctd.csv and the docs/cases.md section. Both run the checks
// above on every entry.
std::string ctd_csv();
std::string ctd_markdown();

}  // namespace tptd::cases
