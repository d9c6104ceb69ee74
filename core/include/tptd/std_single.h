#pragma once
// Simplified tetrahedral decomposition (STD, paper section 5.2): topology kept for one isovalue w.
//
// A face is "ambiguous at w" when its face saddle lies strictly inside and its four corners
// alternate in sign (sign: F >= w is +). STD splits exactly the ambiguous faces at their saddles
// (4 triangles) and every other face along kuhn_face_diagonal, unless `force_split` asks for more
// (CTD's pyramid fix: a face whose neighbour has 4 triangles there; only faces with a face saddle
// strictly inside can be forced). Cases, after the paper:
//   (i)   no ambiguous face, no tunnel: 6-fold (written as six 2-tet pyramids from corners 0 / 7);
//   (ii)  1-5 ambiguous faces, no tunnel: five pyramids from one ambiguous face saddle (with three
//         ambiguous faces the third in increasing saddle value, footnote 2);
//   (iii) a tunnel: six pyramids from a body saddle (also used for configuration 4.1.1, where the
//         6-fold's main diagonal would join two separate blobs: the role of the paper's type 4(a));
//   (iv)  six ambiguous faces, no tunnel: TPTD case (iv)'s diamond (24 tets).
// "Tunnel" is decided by comparison: the candidate decompositions are tried in the order above and
// the first whose sign components at w (which corners are joined in {F >= w} and in {F < w}, and
// how many components contain no corner) equal those of TPTD (topologically exact for every
// isovalue) is taken. Every decision is exact: a vertex's sign at w is that of the exact number it
// stands for (a corner value, a face saddle value n / d, a body saddle value), never of its rounded
// double value, and the ambiguous faces are ordered by exact saddle value (finding FZ2). Faces
// forced by CTD add candidates (apex at a forced face's saddle), and the last resort is an apex at
// a Steiner point: the cell centre, then (tried only against TPTD's reference, finding C4 in
// docs/audit.md) the centres of the eight octants. If none matches, the first candidate that
// builds (never an octant point) is taken and StdResult::matched is false.
//
// Start here: decompose_std(cell, w); volume/'s CTD calls the out-parameter form with
// force_split.
#include <array>

#include "tptd/cell.h"
#include "tptd/decomposition.h"
#include "tptd/saddles.h"

namespace tptd {

enum class StdCase : unsigned char { i = 1, ii = 2, iii = 3, iv = 4 };

struct StdResult {
  StdCase std_case = StdCase::i;
  bool matched = true;  // the sign components at w equal TPTD's
  int apex_face = -1;   // case (ii)
  int apex_body = -1;   // case (iii): body saddle 0 (small) or 1 (big); 2 (any case): a
                        // Steiner point (the centre or an octant's), the last resort
};

// Face `face` is ambiguous at w (face saddle strictly inside, corners alternating in sign).
// @param[in] cell     the eight corner values
// @param[in] saddles  cell_saddles(cell)
// @param[in] face     0-5
// @param[in] w        the isovalue; NaN: false
bool face_ambiguous(const Cell& cell, const CellSaddles& saddles, int face, double w);

// out: corners, the face saddles of the split faces, the body saddle used; tets positively
// oriented. A NaN w means "no isovalue": nothing is ambiguous (6-fold, plus forced splits).
// @param[in]  cell         the eight corner values, finite (not checked)
// @param[in]  saddles      cell_saddles(cell)
// @param[in]  w            the isovalue: finite, or NaN for none
// @param[out] out          replaced by the decomposition
// @param[in]  force_split  null, or per face 0-5: split this face at its saddle too (ignored on
//                          faces without a face saddle strictly inside)
// @return  the case taken, the apex, and whether its sign components at w match TPTD's
StdResult decompose_std(const Cell& cell, const CellSaddles& saddles, double w, Decomposition& out,
                        const std::array<bool, 6>* force_split = nullptr);
// The same without forced faces, returned.
// @throws std::invalid_argument  for a NaN or infinite cell value or an infinite w
Decomposition decompose_std(const Cell& cell, double w);

// Six pyramids from the cell centre (a Steiner point, stored as body saddle 0) over the faces,
// each split at its saddle when it has one inside: the TPTD face rule with no topology claim. The
// volume code uses it, and counts it, only where decompose_tptd throws.
// @param[in]  cell     the eight corner values, finite (not checked)
// @param[in]  saddles  cell_saddles(cell)
// @param[out] out      replaced: corners, the face saddles strictly inside, then the centre
void decompose_centre_fallback(const Cell& cell, const CellSaddles& saddles, Decomposition& out);

// Components of the PL sign sets of a decomposition at w: for every corner the smallest corner in
// its component of {f >= w} (or of {f < w}), plus the number of components that hold no corner.
struct SignComponents {
  std::array<signed char, 8> root{};
  int cornerless_plus = 0, cornerless_minus = 0;
  bool operator==(const SignComponents&) const = default;
};
// By the vertices' double values (Vertex::value >= w).
// @param[in] d  a decomposition whose vertices 0-7 are the corners (as every scheme's are)
// @param[in] w  the isovalue
SignComponents sign_components(const Decomposition& d, double w);
// By the exact values the vertices stand for (corners, face saddles n / d, the cell's body saddles;
// a body saddle vertex that is not one of the cell's counted body saddles is taken as the cell
// centre): what decompose_std compares.
// @param[in] cell, saddles  the cell and cell_saddles(cell)
// @param[in] d              a decomposition of the cell, vertices 0-7 the corners
// @param[in] w              the isovalue, not NaN
SignComponents sign_components(const Cell& cell, const CellSaddles& saddles, const Decomposition& d,
                               double w);

}  // namespace tptd
