#pragma once
// Internal to verify/: the checks that certify() (certificate.cpp) assembles into a Certificate.
#include <string>

#include "tptd/decomposition.h"
#include "tptd/verify/certificate.h"
#include "tptd/verify/exact_analysis.h"

namespace tptd::verify::detail {

// combinatorial_validity.cpp: vertex identities, every interior triangle in exactly two tets with
// opposite orientations, the boundary triangles exactly those the scheme's face rule prescribes
// (v.face_rule), boundary vertices' double positions on their faces. Sets v.combinatorial and
// appends to v.problems.
void check_combinatorics(const Decomposition& d, Scheme scheme, const CertifyOptions& options,
                         const ExactAnalysis& a, Validity& v);

// tptd_decisions.cpp: the exact TPTD case ("i".."v", "impossible") of s_f face saddles and s_b body
// saddles.
std::string exact_case_of(int face_saddles, int body_saddles);

// tptd_decisions.cpp: core's TPTD decisions (case, apex face, diamond axis, small/big corners,
// pyramid and collapsed faces, saddle counts) against the exact ones; appends to c.disagreements
// (and harmless oddities to c.analysis.notes). Needs c.cell and c.exact_case.
void check_decisions(const Decomposition& d, const ExactAnalysis& a, Certificate& c);

}  // namespace tptd::verify::detail
