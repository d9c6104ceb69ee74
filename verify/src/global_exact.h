#pragma once
// Internal to verify/: the exact signs the whole-grid topology (global_topology.cpp) needs,
// computed in global_exact.cpp (the one translation unit of this part that sees CGAL). No CGAL
// here.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "tptd/cell.h"
#include "tptd/verify/exact_analysis.h"
#include "tptd/verify/global_topology.h"

namespace tptd::verify::detail {

// An exact rational isovalue, with its double bracket for fast comparisons with samples.
class IsoValue {
 public:
  explicit IsoValue(const Rational& r);
  ~IsoValue();
  IsoValue(const IsoValue&) = delete;
  IsoValue& operator=(const IsoValue&) = delete;
  // sign(v - w), exact (never needs GMP: w is bracketed by two consecutive doubles).
  int compare_sample(double v) const {
    if (is_double_) return v < lo_ ? -1 : (v > lo_ ? 1 : 0);
    return v <= lo_ ? -1 : 1;
  }
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
  bool is_double_ = false;
  double lo_ = 0, hi_ = 0;  // lo_ <= w <= hi_, consecutive doubles (equal when w is a double)
};

// Where w lies among the levels of one cell (the levels of `analysis`, which must be the exact
// analysis of `cell` without a decomposition).
struct CellLocation {
  enum Kind : unsigned char { located, critical, unlocated } kind = unlocated;
  int interval = -1;   // when located: analysis interval j containing w
  std::string what;    // when critical / unlocated: which number
  int face = -1;       // when critical at a face saddle: the face
  bool exact = false;  // GMP was needed (the interval filter could not decide)
};
CellLocation locate_in_cell(const IsoValue& w, const Cell& cell, const ExactAnalysis& analysis,
                            bool force_exact);

// The critical-value candidates of one cell exactly as locate_in_cell compares them with w (the
// corner values, the face saddles strictly inside a face, the body and degenerate candidates, in
// that order), computed without an analysis, for the fast path of monotone cells.
struct CellCandidates {
  const char* at_w = nullptr;        // the kind of the first candidate equal to w, or nullptr
  int face = -1;                     // its face, when it is a face saddle
  std::array<int, 6> face_saddle{};  // sign(saddle value - w) of a face whose saddle is strictly
                                     // inside it (0 for the other faces); filled when !at_w
  bool exact = false;                // GMP was needed
};
CellCandidates cell_candidates(const IsoValue& w, const Cell& cell, bool force_exact);

// A face with corners g00, g10, g11, g01 (cyclic) whose corners alternate in sign at w (so the
// bilinear saddle is strictly inside): sign(saddle value - w), exact. *exact set when GMP was
// needed.
int face_saddle_vs(const IsoValue& w, double g00, double g10, double g11, double g01,
                   bool force_exact, bool* exact);

// The nearest regular rational on side `direction` (+1 above, -1 below) of w: a rational r with no
// sample value and no critical-value candidate of any of `cells` in (w, r] (resp. [r, w)), where
// `nearest_sample` is the nearest sample value strictly on that side (nullptr: none). `cells` must
// contain every cell whose corner range contains w. Candidates: corner values, face saddle values
// (saddle strictly inside), body critical values (inside or on the boundary), the values of
// degenerate critical sets. Returns "" when there is no sample on that side (w is outside the data
// range on that side: every value there is regular; the caller picks).
std::string regular_neighbour(const IsoValue& w, int direction, const std::vector<Cell>& cells,
                              const double* nearest_sample);

// w + direction (exact), as "p/q".
std::string rational_plus(const Rational& w, int direction);

// Exact orientation of four double points: sign of det[b-a, c-a, d-a] (filtered).
int orient3d_exact(const std::array<double, 3>& a, const std::array<double, 3>& b,
                   const std::array<double, 3>& c, const std::array<double, 3>& d);

}  // namespace tptd::verify::detail
