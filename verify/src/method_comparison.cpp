// Method M against method C on every interval of one cell, with no decomposition: the oracle's
// self-check (the two methods are independent, see topology.h).
#include "tptd/verify/certificate.h"

namespace tptd::verify {

MethodComparison compare_methods(const Cell& cell, bool force_exact) {
  AnalysisOptions ao;
  ao.force_exact = force_exact;
  ao.validity = false;
  const ExactAnalysis a = analyze_exact(cell, nullptr, ao);
  const auto m = morse_topology(a);
  const auto c = mc33_topology(a);
  MethodComparison result;
  for (int j = 0; j <= a.level_count; ++j) {
    if (!c[j].decided()) continue;
    bool agree = true;
    const bool half = !m[j].decided();
    if (half) {
      // degenerate Morse data: compare the half that M decides
      agree = (!m[j].plus.decided || m[j].plus == c[j].plus) &&
              (!m[j].minus.decided || m[j].minus == c[j].minus);
      if (m[j].plus.decided || m[j].minus.decided) ++result.compared;
    } else {
      ++result.compared;
      agree = m[j].same_as(c[j]);
    }
    if (agree) continue;
    MethodDisagreement d;
    d.interval = j;
    d.isovalue = a.isovalue[j];
    d.decided_half_only = half;
    d.morse = m[j];
    d.mc33 = c[j];
    d.mc33_configuration = mc33_configuration(a, j, c[j]).name;
    result.disagreements.push_back(std::move(d));
  }
  return result;
}

}  // namespace tptd::verify
