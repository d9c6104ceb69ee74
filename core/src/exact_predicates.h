#pragma once
// Internal: core's exact topological decisions, each a filtered predicate (a double evaluation with
// an error bound, an exact fallback only when the bound cannot decide; exact_arithmetic.h). One
// file per job:
//   face_saddle_order.cpp   which of two face saddle values is smaller
//   body_saddle_roots.cpp   whether each critical point of F is inside, on or outside the cube
//   body_saddle_exit_face.cpp  which face a body saddle's partner left by (case v, s_b = 1)
//   body_saddle_quick.cpp   cheap exact answers for cells without a body saddle
//   exact_orient3d.cpp      the orientation of four double points (the tiling tests)
//   vertex_value_order.cpp  the exact order of a decomposition's vertex values (corners, face
//                           saddles, body saddles), for the PL threshold topology
#include <array>
#include <vector>

#include "tptd/cell.h"
#include "tptd/decomposition.h"
#include "tptd/saddles.h"

namespace tptd::detail {

// sign(s_a - s_b) of the critical values of the bilinear functions on faces a and b (both with
// d != 0): exactly sign(n_a d_b - n_b d_a) * sign(d_a d_b).
int compare_face_saddle_values(const Cell& cell, int face_a, int face_b, bool exact_only = false);
bool face_saddle_value_less(const Cell& cell, int face_a, int face_b);  // ties: lower face first

// The same for many comparisons on one cell: the filter's face values are computed once.
class FaceSaddleOrder {
 public:
  explicit FaceSaddleOrder(const Cell& cell);
  int compare(int face_a, int face_b) const;
  bool less(int face_a, int face_b) const {  // ties: lower face first
    if (face_a == face_b) return false;
    const int c = compare(face_a, face_b);
    return c < 0 || (c == 0 && face_a < face_b);
  }

 private:
  Cell normalized_;
  std::array<double, 6> n_{}, n_err_{}, d_{}, d_err_{};
  bool small_integer_ = false;  // n_ and d_ exact, compared in double (face_saddle_order.cpp)
};

enum class RootPlace : unsigned char { none, inside, on_boundary, outside };

// Where F's isolated critical points are, decided exactly. With h != 0 (the xyz coefficient) and
// E = -A B C > 0, there are two: root[0] at m + (s/P, s/Q, s/R), root[1] at m - (...) (notation of
// body_saddle.h); root[0] is the smaller exactly when h > 0. With h == 0: at most one, root[0]
// (the solution of the linear gradient system), root[1] = none.
struct BodySaddleRoots {
  int h_sign = 0;  // sign of the xyz coefficient
  int e_sign = 0;  // sign of E (h != 0 only)
  std::array<RootPlace, 2> root{RootPlace::none, RootPlace::none};
};
BodySaddleRoots body_saddle_roots(const Cell& cell);
BodySaddleRoots body_saddle_roots_exact_only(const Cell& cell);  // for the tests

// True when, along some axis, the four edge differences have one strict sign: then F has no
// critical point in the closed cube (body_saddle_quick.cpp). Exact (comparisons of the values).
bool no_critical_point_in_closed_cube(const Cell& cell);

// What body_saddle_roots would say about the existence of critical points, from the signs of h,
// cxy cyz cxz (h == 0) and A, B, C (h != 0), decided in double with a static error bound; exact
// where it answers, `undecided` where the bound cannot decide (then use body_saddle_roots).
enum class QuickBodyNote : unsigned char {
  undecided,
  singular_linear,        // h == 0 and cxy cyz cxz == 0: no isolated critical point
  negative_discriminant,  // h != 0, E < 0
  zero_discriminant,      // h != 0, E == 0
  critical_point          // isolated critical points exist (where: body_saddle_roots)
};
QuickBodyNote quick_body_saddle_note(const Cell& cell);

// With h != 0 and E > 0: the cube face that the segment from root `inside_root` (0 or 1, strictly
// inside) to the other root crosses first (body_saddle_exit_face.cpp).
int body_saddle_exit_face(const Cell& cell, int inside_root, bool exact_only = false);

// A, B, C of `normalized` (the cell as returned by normalized_cell) to within a few ulps: evaluated
// in double when the error bound allows, else exactly and rounded. Positions only, no decisions.
std::array<double, 3> body_saddle_abc(const Cell& normalized);

// The rank of every vertex value of `d` (decomposed from `cell` with `saddles`) in the exact order
// of the critical values the vertices stand for (corner values, face saddle values n/d, body saddle
// values); equal values get equal ranks. Body saddle i is saddles.body.root[i].
std::vector<double> exact_value_ranks(const Cell& cell, const CellSaddles& saddles,
                                      const Decomposition& d, bool exact_only = false);

// sign(det[b-a, c-a, d-a]) of the double points, exact (finite coordinates).
int orient3d_sign(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                  bool exact_only = false);

}  // namespace tptd::detail
