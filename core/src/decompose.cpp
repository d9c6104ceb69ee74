#include "tptd/decompose.h"

#include <stdexcept>
#include <string>

#include "tptd/five_fold.h"
#include "tptd/six_fold.h"
#include "tptd/tptd.h"

namespace tptd {

Decomposition decompose(const Cell& cell, Scheme scheme) {
  // A NaN or Inf corner has no trilinear meaning; the schemes would emit NaN positions (found by
  // libfuzzer/fuzz_cell_oracle: TPTD on "inf -1 1 -1 1 -1 1 -1" gave a face saddle at (0, nan,
  // nan)).
  if (!all_finite(cell)) throw std::invalid_argument("cell values must be finite");
  switch (scheme) {
    case Scheme::five_fold:
      return decompose_five_fold(cell, 0);
    case Scheme::six_fold:
      return decompose_six_fold(cell);
    case Scheme::tptd:
      return decompose_tptd(cell);
    default:
      break;
  }
  throw std::invalid_argument("scheme '" + std::string(to_string(scheme)) +
                              "' needs an isovalue or interval; use the volume functions");
}

}  // namespace tptd
