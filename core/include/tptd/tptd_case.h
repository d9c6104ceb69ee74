#pragma once
// The paper's TPTD cases (i)-(v), decided from s_f (face saddles) and s_b (body saddles).
//   (i)   s_b = 0, s_f = 0        (ii)  s_b = 0, 1 <= s_f <= 4     (iii) s_b = 1, 0 <= s_f <= 4
//   (iv)  s_b = 0, s_f = 6        (v)   s_b in {1, 2}, s_f = 6
// The paper says s_f = 5, and s_b = 2 with s_f < 6, cannot occur: those come out as `impossible`,
// never as one of the five cases.
// Start here: classify_tptd(s_f, s_b).
#include <string_view>

namespace tptd {

enum class TptdCase : unsigned char { i = 1, ii = 2, iii = 3, iv = 4, v = 5, impossible = 0 };

// @param[in] face_saddle_count  s_f (CellSaddles::face_count)
// @param[in] body_saddle_count  s_b (CellSaddles::body_count())
// @return  the case; `impossible` for any other combination, including out-of-range counts
TptdCase classify_tptd(int face_saddle_count, int body_saddle_count);

// "i", "ii", "iii", "iv", "v" or "impossible".
std::string_view to_string(TptdCase c);

}  // namespace tptd
