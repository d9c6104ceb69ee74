#pragma once
// The exact global topology of a whole grid of samples (docs/verification.md, "Whole grids").
//
// F is the piecewise trilinear interpolant of the samples (each double taken as the exact rational
// it is) on the closed box B = [0, nx-1] x [0, ny-1] x [0, nz-1]. For an exact rational isovalue w
// this computes the Betti numbers of U+ = {F >= w}, U- = {F <= w} and S = {F = w}; for A < B those
// of the interval volume I = {A <= F <= B}. Exact, no epsilon: every sign is decided by verify's
// exact machinery (interval filter, then GMP), and exact work is done only in the cells whose
// corners are not all on one side of w.
//
// Only a regular w is certified: w must differ from every sample value and from every critical
// value of every cell whose corner range contains w (face saddles strictly inside a face, body
// saddles strictly inside a cell, the values of degenerate critical sets). Otherwise the status is
// `critical`, with the nearest regular rationals on each side, and nothing is certified (unless
// `nudge` asks for one of them).
//
// No CGAL in this header; no printing anywhere.
//
// Start here: global_topology(grid, parse_rational("0.5")); global_interval_topology for I.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tptd/verify/topology.h"
#include "tptd/volume.h"

namespace tptd::verify {

// The samples: core's plain Volume (x fastest; spacing and origin do not change the topology).
using Grid = ::tptd::Volume;

// An exact rational, as text: "p/q", "p", or a decimal literal ("150.5", "-1.25e-3"), which is
// read as the exact decimal it spells (NOT as the double nearest to it). Normalized to "p/q" (q >
// 0, lowest terms) by normalize_rational; from_double gives the exact value of a double.
struct Rational {
  std::string text = "0/1";
};
// Throws std::invalid_argument on a malformed text.
// @param[in] text  "p/q" (q != 0), "p", or a decimal with an optional exponent (its power of ten
//                  within +-400); white space is ignored
// @return  the value normalized to "p/q"
Rational parse_rational(const std::string& text);
// @param[in] value  finite; std::invalid_argument otherwise
// @return  its exact value as "p/q"
Rational rational_from_double(double value);
// A double near the value (for printing and approximate work only).
// @throws std::invalid_argument  when r.text is malformed (as parse_rational)
double rational_approx(const Rational& r);
// -1, 0, +1: sign of a - b.
// @throws std::invalid_argument  when a text is malformed (as parse_rational)
int compare_rationals(const Rational& a, const Rational& b);

enum class Nudge : unsigned char {
  none,  // a critical isovalue is reported and nothing is certified
  up,    // a critical isovalue is replaced by the nearest regular rational above it (see below)
  down,  // ... below it
};

struct GlobalOptions {
  Nudge nudge = Nudge::none;
  bool force_exact = false;  // skip the interval filters (tests of the filter)
  // Decide a crossing cell along one of whose axes F is monotone from one face (docs, fact 8)
  // instead of the full exact analysis; off only to compare the two in tests.
  bool fast_cells = true;
  unsigned threads =
      1;  // threads of the cell pass (0: all cores); the result does not depend on it
};

enum class GlobalStatus : unsigned char {
  certified,  // every cell decided, Betti numbers exact
  critical,   // the isovalue is a critical value: nothing certified
  undecided,  // some cell could not be decided (a degenerate cell whose level could not be
              // located, or where neither Morse method M nor MC33 method C decides): nothing
              // certified
  bad_input,  // dims < 2 on some axis, wrong value count, a NaN or infinite sample
};
const char* to_string(GlobalStatus s);  // "certified", "critical", "undecided", "bad_input"

// Where an isovalue is critical: the first critical point found (in cell order).
struct CriticalWitness {
  std::string kind;  // "sample", "face saddle", "body saddle", "degenerate critical set"
  std::array<std::size_t, 3> where{0, 0, 0};  // the sample's index, or the cell's lowest corner
  int face = -1;  // for a face saddle: the face (0..5, README's numbering) of that cell
};

struct GlobalTopology {
  GlobalStatus status = GlobalStatus::bad_input;
  std::string message;  // why not certified
  Rational isovalue;    // the value the Betti numbers belong to (after a nudge)
  Rational requested;   // the value asked for
  bool nudged = false;
  Betti plus, minus, surface;  // U+ = {F >= w}, U- = {F <= w}, S = {F = w}
  // When the requested value is critical: what makes it so, and the nearest regular rationals:
  // regular_below < w < regular_above, with no critical value of the grid in [regular_below, w)
  // and none in (w, regular_above] (each is the dyadic rational with the fewest bits that fits,
  // or a bisection point; empty when w lies below / above every sample).
  CriticalWitness witness;
  std::string regular_below, regular_above;
  // Work done.
  std::size_t cells = 0;
  std::size_t crossing_cells = 0;  // cells whose corners are not all on one side of w
  std::size_t exact_cells = 0;     // cells where some sign needed GMP (the interval filter failed)
  std::size_t method_c_cells = 0;  // cells decided by method C because method M was undecided
  std::size_t alternating_faces = 0;
  std::size_t monotone_cells = 0;  // crossing cells decided by the monotone fast path
};

// Bad input is reported in the result (status bad_input and message), not thrown.
// @param[in] grid     the samples: dims >= 2 on every axis, at most 2^32 - 2 samples,
//                     values.size() == nx*ny*nz, all finite
// @param[in] w        the isovalue (any text parse_rational reads)
// @param[in] options  whether a critical w is nudged, and the filter
// @return  the status, the Betti numbers of U+, U-, S when certified, the witness and regular
//          neighbours when w is critical, and counts of the work done
GlobalTopology global_topology(const Grid& grid, const Rational& w,
                               const GlobalOptions& options = {});

struct GlobalIntervalTopology {
  GlobalStatus status = GlobalStatus::bad_input;
  std::string message;
  Betti interval;             // I = {A <= F <= B}
  GlobalTopology at_a, at_b;  // the two thresholds (each may be nudged by options.nudge)
};
// A < B required (else bad_input). A nudge that would make A >= B is bad_input too.
// @param[in] grid, options  as global_topology, which runs at A and at B
// @param[in] a, b           the thresholds A < B
// @return  the worse status of the two thresholds (message prefixed "A: " or "B: "), or I's
//          Betti numbers when both are certified
GlobalIntervalTopology global_interval_topology(const Grid& grid, const Rational& a,
                                                const Rational& b,
                                                const GlobalOptions& options = {});

// I from the thresholds by Mayer-Vietoris (docs): B = I u ({F <= A} + {F >= B}), I n (...) =
// S(A) + S(B). Exposed for tests.
// @param[in] at_a, at_b  certified results at A < B (not checked)
Betti interval_from_thresholds(const GlobalTopology& at_a, const GlobalTopology& at_b);

}  // namespace tptd::verify
