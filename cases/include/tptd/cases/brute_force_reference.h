#pragma once
// An independent brute-force reference for the global topology of a grid (validation of
// global_topology.h; shares no code with it): sample F exactly on a grid refined r times per cell
// edge and read off the topology of cubical inner approximations:
//
//   Q+ = the small cells (vertices, axis edges, squares, cubes of the refined grid) whose vertices
//        are all above w. Inside one grid cell F is linear on axis edges, bilinear on squares,
//        trilinear on cubes, so its minimum over a small cell is at a vertex: |Q+| lies inside
//        {F > w} EXACTLY (no false connections), and every component of U+ contains a grid vertex.
//        b0 by union-find along axis edges; chi = V - E + F - C counted cell by cell; b2 = the
//        components of the complement of |Q+| that miss the box boundary, which are the
//        26-adjacency classes of the vertices below w (two vertices of one small cube are joined
//        through its open cells); b1 = b0 + b2 - chi. U- (Q-) the same way.
//   S    by Mayer-Vietoris from U+ and U-.
//   I    (A <= F <= B): b0 from the cubical inner approximation on the vertices in (A, B);
//        chi(I) = chi(U+(A)) + chi(U-(B)) - 1 (chi_c is additive and {F >= A} = I + {F > B});
//        b2 = bounded complementary components, those of {F < A} plus those of {F > B}.
//
// What can go wrong is only resolution: a neck of U+ thinner than the spacing breaks a connection.
// Every F_r sample is computed exactly: the grid values and w are dyadic doubles, scaled by one
// power of two to integers, and r^3 F is an integer (__int128). A grid whose values span too many
// binary orders is rejected (representable == false). Convergence criterion (the validation's):
// the results at r = 5, 9 and 17 (nested grids) agree and no refined sample equals w.
#include <array>
#include <cstddef>
#include <vector>

namespace tptd::cases::reference {

struct RefBetti {
  int b0 = 0, b1 = 0, b2 = 0;
  bool operator==(const RefBetti&) const = default;
};

struct RefGrid {
  std::array<std::size_t, 3> dims{0, 0, 0};
  std::vector<double> values;  // x fastest
};

struct RefLevel {
  bool ok = false;  // no refined sample equals w
  RefBetti plus, minus, surface;
  int chi_plus = 0, chi_minus = 0;
  bool operator==(const RefLevel& o) const {
    return ok == o.ok && plus == o.plus && minus == o.minus && surface == o.surface;
  }
};

// At resolution r (refinements per cell edge). representable: false when the values cannot be
// scaled to integers that fit.
RefLevel reference_level(const RefGrid& g, double w, int r, bool* representable);

struct RefInterval {
  bool ok = false;
  RefBetti interval;
  bool operator==(const RefInterval& o) const { return ok == o.ok && interval == o.interval; }
};
RefInterval reference_interval(const RefGrid& g, double a, double b, int r, bool* representable);

}  // namespace tptd::cases::reference
