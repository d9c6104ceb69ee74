#pragma once
// The geometric checks every decomposition of the unit cube must pass, in double precision (the
// exact version lives in verify/). Used by the tests and by `tptd demo`.
// Start here: check_tiling(d, face_split_of(scheme), &saddles).
#include <string>

#include "tptd/decomposition.h"
#include "tptd/saddles.h"

namespace tptd {

enum class FaceSplit {
  kuhn,           // every face along kuhn_face_diagonal (6-fold)
  five_fold_0,    // every face along the diagonal joining its corners of odd bit count
  five_fold_1,    // every face along the diagonal joining its corners of even bit count
  tptd_face_rule  // 4 triangles at a face saddle where there is one, else kuhn
};

struct TilingReport {
  std::string problem;    // empty when every check passed, else each failure followed by "; "
  double min_volume = 0;  // smallest tet volume seen (infinity without tets)
};

// Checks: every tet positively oriented; volumes sum to 1 (within 1e-12); every cube face covered
// exactly by the triangles `split` prescribes; every interior triangle shared by exactly two tets.
// Vertices on a face are recognised by identity (corner bits, face saddle index), not position.
// @param[in] d        the decomposition to check
// @param[in] split    the face triangles expected
// @param[in] saddles  the cell's saddles, which tptd_face_rule needs; null: kuhn on every face
// @return  the report; a tet with an out-of-range vertex index stops the checks at once
TilingReport check_tiling(const Decomposition& d, FaceSplit split, const CellSaddles* saddles);

// The face split a single-cell scheme prescribes (5-fold with the given parity).
// @param[in] scheme            five_fold, six_fold; any other scheme gives tptd_face_rule
// @param[in] five_fold_parity  0 or 1 (lowest bit used), for five_fold only
FaceSplit face_split_of(Scheme scheme, int five_fold_parity = 0);

}  // namespace tptd
