// TPTD case (ii): no body saddle, 1 to 4 face saddles. One face saddle is the apex of five
// pyramids, one over each other face; each pyramid follows the face rule (4 tets over a face with a
// saddle, 2 over one without). The apex face ends up split into four triangles at its saddle.
//
// Which saddle: with 3 or 4 face saddles the paper takes the second biggest. We take the second
// biggest whenever there are at least 2 (ties in value: the lower face counts as smaller), and the
// only one when there is 1.
#include "tptd/cube.h"
#include "tptd_cases.h"

namespace tptd::detail {

void tptd_case_ii_face_apex(const CellSaddles& s, DecompositionBuilder& b) {
  int faces[6];
  const int n = faces_by_saddle_value(b.cell(), s, faces);
  const int apex_face = n == 1 ? faces[0] : faces[n - 2];
  b.result().decisions.apex_face = apex_face;
  b.cone_from_face_saddle(apex_face);
}

}  // namespace tptd::detail
