#include "tptd/tptd.h"

#include <algorithm>
#include <sstream>

#include "exact_predicates.h"
#include "tptd_cases.h"

namespace tptd {

namespace detail {

int faces_by_saddle_value(const Cell& cell, const CellSaddles& s, int (&faces)[6]) {
  int n = 0;
  for (int f = 0; f < 6; ++f)
    if (s.face[f].inside()) faces[n++] = f;
  if (n < 2) return n;  // nothing to order
  // The double values decide when they differ by more than their error bound (the filter inside
  // face_saddle_value_less); near ties are decided exactly. Insertion sort: at most 6 faces.
  const FaceSaddleOrder order(cell);
  for (int i = 1; i < n; ++i)
    for (int j = i; j > 0 && order.less(faces[j], faces[j - 1]); --j)
      std::swap(faces[j], faces[j - 1]);
  return n;
}

}  // namespace detail

void decompose_tptd(const Cell& cell, const CellSaddles& saddles, Decomposition& out) {
  const TptdCase c = classify_tptd(saddles.face_count, saddles.body.count);
  if (c == TptdCase::impossible) {
    std::ostringstream message;
    message.precision(17);
    message << "TPTD: s_f = " << saddles.face_count << ", s_b = " << saddles.body.count
            << " cannot occur per the paper; cell values:";
    for (double v : cell.values) message << ' ' << v;
    throw ImpossibleCaseError(message.str());
  }
  detail::DecompositionBuilder b(cell, &saddles, out);
  out.decisions.tptd_case = c;
  switch (c) {
    case TptdCase::i:
      detail::tptd_case_i_six_fold(b);
      break;
    case TptdCase::ii:
      detail::tptd_case_ii_face_apex(saddles, b);
      break;
    case TptdCase::iii:
      detail::tptd_case_iii_body_apex(b);
      break;
    case TptdCase::iv:
      detail::tptd_case_iv_diamond(saddles, b);
      break;
    case TptdCase::v:
      detail::tptd_case_v_two_pyramids(saddles, b);
      break;
    case TptdCase::impossible:
      break;
  }
}

Decomposition decompose_tptd(const Cell& cell) {
  require_finite(cell);
  Decomposition d;
  decompose_tptd(cell, cell_saddles(cell), d);
  return d;
}

}  // namespace tptd
