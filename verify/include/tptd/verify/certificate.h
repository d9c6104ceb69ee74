#pragma once
// The certificate for (cell, scheme): on every open interval between consecutive exact critical
// values / PL vertex values (and below / above all of them), one exact isovalue at which the PL
// topology of the decomposition is compared with the trilinear topology (method M, cross-checked
// by method C). Passing every interval proves the scheme right at every non-critical isovalue of
// the cell. Plus exact geometric validity and the exact version of every TPTD decision.
//
// Start here for tptd_verify (namespace tptd::verify), the exact oracle; CGAL and GMP are used
// here and nowhere else. Main entry points: certify (here) proves one cell's decomposition right
// or says where it is wrong; compare_methods cross-checks the two trilinear methods;
// global_topology (global_topology.h) and mesh_topology (mesh_topology.h) do whole grids and
// meshes. The exact facts behind them: exact_analysis.h; Betti numbers and MC33: topology.h.
// tptd_verify depends on core and text only; it returns structs and prints nothing.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "tptd/cell.h"
#include "tptd/decomposition.h"
#include "tptd/verify/exact_analysis.h"
#include "tptd/verify/topology.h"

namespace tptd::verify {

struct CertifyOptions {
  bool force_exact = false;   // no interval filter (for benchmarks and tests of the filter)
  bool exact_volume = false;  // compute volume sums exactly (they are otherwise implied, see docs)
  bool method_c = true;       // also run the MC33 classification and compare it with method M
  int five_fold_parity = 0;   // which 5-fold pattern (the scheme five_fold)
  // Scheme::std_single: the isovalue w whose face rule is checked (and that certify(cell, scheme)
  // decomposes at). A face must be split at its face saddle exactly when it is ambiguous at w:
  // face saddle strictly inside (exact) and corners alternating in sign at w (F >= w is +, double
  // comparisons, exact); otherwise along the Kuhn diagonal. NaN: no isovalue, nothing ambiguous.
  double std_isovalue = std::numeric_limits<double>::quiet_NaN();
  // Scheme::std_single: faces CTD forces (the neighbour splits them, docs/volumes.md): such a face
  // must be split when its face saddle is inside (exact, or inside once ties are broken), else
  // along the Kuhn diagonal.
  std::array<bool, 6> std_forced{};
};

struct IntervalRow {
  int index = 0;                // the interval j, 0..ExactAnalysis::level_count
  double lower = 0, upper = 0;  // approximations of the bounds (-inf / +inf at the ends)
  double isovalue = 0;          // exact dyadic (unless isovalue_text is non-empty)
  std::string isovalue_text;    // exact "p/q"
  Topology trilinear;           // method M (method C where M is undecided, see trilinear_by_c)
  bool trilinear_by_c = false;  // M could not decide (degenerate Morse data); C decided
  Topology pl;                  // the decomposition
  bool mc33_checked = false;
  bool mc33_agrees = true;         // method C == method M (when both decided)
  std::string mc33_configuration;  // method C's MC33 configuration, "4.1.2" (Mc33Configuration)
  bool decided = true;
  bool match = false;  // decided and PL == trilinear
  std::string note;    // why undecided / what differs
};

struct Validity {
  // The face rule checked per face (Scheme::std_single: 'a' ambiguous at w, split; 'f' forced,
  // split; 'k' Kuhn diagonal; other schemes: 's' split at the saddle, 'k' Kuhn, 'o' the other
  // diagonal).
  std::array<char, 6> face_rule{};
  bool combinatorial = false;         // identities unique, every interior triangle in exactly two
                                      // tets (opposite orientations), boundary == prescribed faces
  std::vector<std::string> problems;  // one entry per problem found
  ExactValidity exact_positions;      // vertices at their exact identities
  ExactValidity double_positions;     // vertices at the emitted doubles
  bool ok() const {
    return combinatorial && exact_positions.all_positive && exact_positions.volume_is_one &&
           double_positions.all_positive && double_positions.volume_is_one;
  }
};

struct Certificate {
  Cell cell;
  Scheme scheme = Scheme::tptd;
  Decomposition decomposition;  // the decomposition under test
  ExactAnalysis analysis;
  std::vector<IntervalRow> rows;  // one per interval, 0..analysis.level_count
  Validity validity;
  std::vector<std::string> disagreements;  // double decisions vs exact ones
  std::string exact_case;                  // exact TPTD case ("i".."v", "impossible")
  bool all_decided = true;
  bool all_match = true;    // every decided row matches
  bool mc33_agrees = true;  // M == C on every row both decided
  // Proves the scheme right on the cell: valid, every row decided and matching.
  bool certified() const { return validity.ok() && all_decided && all_match; }
  std::vector<int> failing_rows() const;  // indices of the decided rows that do not match
};

// Decomposes with core (decompose(cell, scheme); 5-fold with options.five_fold_parity; STD with
// decompose_std at options.std_isovalue with options.std_forced) and certifies. If core throws,
// the certificate has no decomposition: validity fails and the message is in disagreements.
// Throws std::invalid_argument for a cell with a NaN or infinite value.
// @param[in] cell     the eight corner values
// @param[in] scheme   five_fold, six_fold, tptd or std_single (ctd: core throws, as above)
// @param[in] options  the filter, volume, method C, 5-fold parity and STD settings
// @return  the certificate: one row per interval, validity, decisions; certified() is the verdict
Certificate certify(const Cell& cell, Scheme scheme, const CertifyOptions& options = {});
// Certifies a given decomposition of the cell; `scheme` names the face rule it must obey.
// @param[in] cell           the eight corner values
// @param[in] decomposition  vertices named by identity (kind, index) as core names them, tets
//                           indexing them; vertices with a non-finite position make an
//                           invalid certificate (trilinear rows only), not an exception
// @param[in] scheme         the face rule to check; tptd also checks every TPTD decision
// @param[in] options        as above (five_fold_parity and the std_ fields pick the face rule)
// @return  the certificate
// @throws std::invalid_argument  for a cell with a NaN or infinite value
// @throws std::length_error      for a decomposition of more than 32 vertices
Certificate certify(const Cell& cell, const Decomposition& decomposition, Scheme scheme,
                    const CertifyOptions& options = {});

// One interval on which method M and method C disagree.
struct MethodDisagreement {
  int interval = 0;
  double isovalue = 0;  // exact dyadic, or an approximation of the exact "p/q"
  bool decided_half_only =
      false;             // M undecided (degenerate Morse data): the half M decided differs
  Topology morse, mc33;  // M's and C's answers
  std::string mc33_configuration;  // the interval's MC33 configuration (from C)
};
struct MethodComparison {
  int compared = 0;  // intervals compared (wholly, or the half M decides)
  std::vector<MethodDisagreement> disagreements;
};
// Method M vs method C on every interval of a cell (no decomposition).
// @param[in] cell         the eight corner values
// @param[in] force_exact  skip the interval filter
// @return  the intervals compared (those method C decides) and each disagreement
// @throws std::invalid_argument  for a cell with a NaN or infinite value
MethodComparison compare_methods(const Cell& cell, bool force_exact = false);

}  // namespace tptd::verify
