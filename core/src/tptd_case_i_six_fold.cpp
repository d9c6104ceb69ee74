// TPTD case (i): no face saddle, no body saddle. The 6-fold decomposition, which obeys the face
// rule because every face is split along its Kuhn diagonal.
#include "tptd_cases.h"

namespace tptd::detail {

void tptd_case_i_six_fold(DecompositionBuilder& b) {
  b.add_kuhn_tets();
}

}  // namespace tptd::detail
