#include "tptd/cases/mc33.h"

#include <cmath>

namespace tptd::cases {

int interval_containing(const verify::ExactAnalysis& a, double w, double margin) {
  const int L = a.level_count;
  for (int l = 0; l < L; ++l)
    if (std::fabs(a.level_approx[l] - w) <= margin * (1 + std::fabs(w))) return -1;
  int j = 0;
  while (j < L && a.level_approx[j] < w) ++j;
  return j;
}

}  // namespace tptd::cases
