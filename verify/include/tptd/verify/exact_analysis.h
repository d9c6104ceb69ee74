#pragma once
// The exact facts about one cell (and optionally one decomposition of it) that the rest of the
// oracle needs, computed in exact arithmetic (with an interval filter in front) by
// exact_analysis.cpp. CGAL stays behind this header: only the units that include
// src/exact_number.h see it. Everything here is combinatorial:
// signs, comparisons and ranks ("levels"), plus approximations and exact texts for printing.
//
// Levels: every number that matters (corner values, the values of face saddles strictly inside
// their faces, of body saddles strictly inside the cube, of every vertex of the decomposition under
// test) is given a level: its rank among the DISTINCT exact values, ascending. Interval j (0..L)
// lies between level j-1 and level j (interval 0 below everything, interval L above everything);
// isovalue[j] is an exact dyadic rational strictly inside interval j.
//
// Start here: analyze_exact; certify (certificate.h) is what most callers want.
#include <array>
#include <string>
#include <vector>

#include "tptd/cell.h"
#include "tptd/decomposition.h"

namespace tptd::verify {

enum class FaceStatus : unsigned char {
  inside,       // the bilinear critical point lies strictly inside the face: a face saddle
  outside,      // it lies outside the closed face
  on_boundary,  // it lies exactly on the face's boundary (then two corners of an edge are equal)
  none          // d == 0: no isolated critical point
};

struct ExactFace {
  FaceStatus status = FaceStatus::none;
  int level = -1;             // when inside
  int inward_sign = 0;        // sign of the derivative of F into the cube at the saddle (inside)
  std::array<int, 2> up{};    // the two corners of the face above the saddle value (inside)
  std::array<int, 2> down{};  // the two below
  // On the boundary, but separated once ties are broken by corner number (core's simulation of
  // simplicity): core uses this face saddle, placed 1/1024 inside the face (the position this
  // oracle then checks), with the exact critical value.
  bool inside_by_ties = false;
};

struct ExactBody {
  int level = -1;                   // the level of the saddle's value
  int det_sign = 0;                 // sign of F_xy F_xz F_yz at the saddle (= sign of det Hessian)
  int fxy_sign = 0;                 // sign of F_xy at the saddle
  std::array<int, 2> plus_join{};   // U+ 1-handle (det > 0): corners whose components it joins
  std::array<int, 2> minus_join{};  // U- 1-handle (det < 0): corners whose components it joins
};

struct Degeneracy {
  int level = -1;      // level of the degenerate critical value; -1: unknown (affects everything)
  std::string reason;  // what is degenerate
};

struct ExactValidity {
  bool checked = false;       // false: not computed (no decomposition, or validity off)
  bool all_positive = false;  // every tet positively oriented (exact)
  int non_positive_tets = 0;
  bool volume_is_one = false;  // sum of volumes exactly 1
  std::string volume_text;     // the exact sum (when computed exactly) or "1 (implied)"
};

struct ExactAnalysis {
  std::array<double, 8> corner_values{};  // the cell
  int level_count = 0;
  std::vector<double> level_approx;  // a double near each level's exact value
  std::vector<double> isovalue;      // level_count + 1 exact isovalues (doubles, exact dyadics)
  std::vector<std::string> isovalue_text;  // "" when isovalue[j] is exact; else the exact "p/q"
                                           // (isovalue[j] is then only an approximation)
  std::array<int, 8> corner_level{};       // the level of each corner value
  std::array<ExactFace, 6> face{};
  int face_count = 0;               // exact s_f
  int body_count = 0;               // exact s_b (strictly inside)
  std::array<ExactBody, 2> body{};  // ascending value
  bool body_equal_values = false;   // the two body saddles have equal values (h == 0 never has 2)
  std::vector<Degeneracy> degeneracies;
  std::vector<std::string> notes;  // harmless oddities (coinciding critical values...)

  // The decomposition under test (when given).
  std::vector<int> vertex_level;            // per decomposition vertex
  std::vector<std::string> mapping_issues;  // identities that could not be mapped exactly
  ExactValidity valid_exact;                // with vertices at their exact identities
  ExactValidity valid_double;               // with the double coordinates emitted

  bool filtered = true;  // true when the interval filter decided everything
};

struct AnalysisOptions {
  bool force_exact = false;   // skip the interval filter
  bool exact_volume = false;  // compute the volume sums exactly even when they are implied
  bool validity = true;       // orientation / volume checks of the decomposition
};

// decomposition may be null (cell only).
// @param[in] cell           the eight corner values
// @param[in] decomposition  null, or a decomposition of the cell whose vertices are named by
//                           identity (kind, index) as core names them
// @param[in] options        the filter, exact volumes, validity checks
// @return  the levels, exact saddles, degeneracies, and for a decomposition its vertex levels and
//          validity; `filtered` says whether the interval filter alone decided
// @throws std::invalid_argument  for a NaN or infinite cell value or vertex coordinate
ExactAnalysis analyze_exact(const Cell& cell, const Decomposition* decomposition,
                            const AnalysisOptions& options = {});

// Exact texts ("p/q", "p", or "a + (b)*sqrt(D)") of the cell's critical values and positions,
// for reports.
struct ExactTexts {
  std::array<std::string, 8> corner_value;
  std::array<std::string, 6> face_value;  // "" when no face saddle
  std::array<std::array<std::string, 3>, 6> face_position;
  std::array<std::string, 2> body_value;
  std::array<std::array<std::string, 3>, 2> body_position;
  std::string discriminant;  // D of the shared square root, "" if h == 0
  std::array<double, 6> face_value_approx{};
  std::array<std::array<double, 3>, 6> face_position_approx{};
  std::array<double, 2> body_value_approx{};
  std::array<std::array<double, 3>, 2> body_position_approx{};
  int face_count = 0, body_count = 0;
};
// Always in exact arithmetic (no filter).
// @param[in] cell  the eight corner values, finite (not checked)
// @return  the texts and double approximations of the face saddles strictly inside and the body
//          saddles; corner values as rational_text
ExactTexts exact_texts(const Cell& cell);

// Exact text of a double as a reduced fraction "p/q" (always with the denominator, "-3/1").
// @param[in] value  finite (not checked)
std::string rational_text(double value);

}  // namespace tptd::verify
