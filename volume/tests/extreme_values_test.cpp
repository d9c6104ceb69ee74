// Values near +-DBL_MAX (finding C2, docs/audit.md): the cut points of the marching and the clip
// must stay finite and on their segment, and plain values must be cut exactly as before.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>

#include "edge_cut.h"
#include "tptd/volume/volume_mesh.h"

namespace {

using namespace tptd;
using namespace tptd::volume;

TEST(EdgeCutParameter, IsThePlainQuotientWhereNothingOverflows) {
  const double cases[][3] = {{0, 1, 0.25}, {-2, 3, 0.7}, {5, -1, 2}, {1e300, -1e300, 3e299},
                             {1e-310, -3e-310, 0}, {80, 83, 80.3}};
  for (const auto& c : cases)
    EXPECT_EQ(edge_cut_parameter(c[0], c[1], c[2]), (c[2] - c[0]) / (c[1] - c[0]));
}

TEST(EdgeCutParameter, StaysFiniteAndOnTheSegmentAtTheLargestMagnitudes) {
  const double big = DBL_MAX;
  const double cases[][3] = {{big, -big, -7.11008579585075e+299}, {big, -big, 0},
                             {-big, big, big}, {-big, big, -big}, {big, -big, -big},
                             {-big, 1, -1e308}, {big, 5e-324, 1.5e308}};
  for (const auto& c : cases) {
    const double t = edge_cut_parameter(c[0], c[1], c[2]);
    EXPECT_TRUE(std::isfinite(t)) << c[0] << " " << c[1] << " " << c[2];
    EXPECT_GE(t, 0.0);
    EXPECT_LE(t, 1.0);
  }
  EXPECT_EQ(edge_cut_parameter(big, -big, 0), 0.5);
  EXPECT_EQ(edge_cut_parameter(-big, big, big), 1.0);
  EXPECT_EQ(edge_cut_parameter(-big, big, -big), 0.0);
}

// The smallest reproducer of C2: one cell, x fastest.
Volume c2_cell() {
  Volume v;
  v.dims = {2, 2, 2};
  v.values = {DBL_MAX, -2, -1, -DBL_MAX, -5e-324, -4.97342764e-316, 0, -6.63123685e-316};
  return v;
}

template <class Mesh>
std::size_t non_finite_points(const Mesh& m) {
  std::size_t n = 0;
  for (const auto& p : m.points)
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) ++n;
  return n;
}

// Every point inside the grid's box (the cut points lie on segments between points of the box).
template <class Mesh>
std::size_t points_outside(const Mesh& m, const Volume& v) {
  std::size_t n = 0;
  for (const auto& p : m.points)
    for (int a = 0; a < 3; ++a)
      if (p[a] < v.origin[a] || p[a] > v.origin[a] + v.spacing[a] * double(v.dims[a] - 1)) ++n;
  return n;
}

const Scheme kSchemes[] = {Scheme::five_fold, Scheme::six_fold, Scheme::tptd, Scheme::std_single,
                           Scheme::ctd};

TEST(ExtremeValues, TheC2CellGivesFinitePointsInEveryScheme) {
  const Volume v = c2_cell();
  for (Scheme s : kSchemes) {
    VolumeOptions o;
    o.scheme = s;
    const TriMesh iso = isosurface(v, -7.11008579585075e+299, o);
    EXPECT_GT(iso.triangles.size(), 0u);
    EXPECT_EQ(non_finite_points(iso), 0u) << int(s);
    EXPECT_EQ(points_outside(iso, v), 0u) << int(s);
    const TetMesh iv = interval_volume(v, -7.11008579585075e+299, 1e300, o);
    EXPECT_GT(iv.tets.size(), 0u);
    EXPECT_EQ(non_finite_points(iv), 0u) << int(s);
    EXPECT_EQ(points_outside(iv, v), 0u) << int(s);
  }
}

// Seeded volumes of values drawn from {+-DBL_MAX, +-1e308, +-1, +-tiny, 0} at levels drawn from
// the same magnitudes: no point may be non-finite or leave the box.
TEST(ExtremeValues, RandomExtremeVolumesGiveFinitePoints) {
  const double pool[] = {DBL_MAX, -DBL_MAX, 1e308, -1e308, 8.98846567431158e+307, 1, -1, 5e-324,
                         -5e-324, 0, 1e150, -1e150};
  std::uint64_t x = 7;
  auto next = [&] {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    return x >> 33;
  };
  for (int trial = 0; trial < 40; ++trial) {
    Volume v;
    v.dims = {3, 3, 2};
    v.values.resize(18);
    for (double& s : v.values) s = pool[next() % 12];
    const double a = pool[next() % 12] * 0.75, b = std::nextafter(a, DBL_MAX) * 0.5 + DBL_MAX / 4;
    for (Scheme s : kSchemes) {
      VolumeOptions o;
      o.scheme = s;
      const TriMesh iso = isosurface(v, a, o);
      EXPECT_EQ(non_finite_points(iso), 0u) << trial << " " << int(s);
      EXPECT_EQ(points_outside(iso, v), 0u) << trial << " " << int(s);
      if (a < b) {
        const TetMesh iv = interval_volume(v, a, b, o);
        EXPECT_EQ(non_finite_points(iv), 0u) << trial << " " << int(s);
        EXPECT_EQ(points_outside(iv, v), 0u) << trial << " " << int(s);
      }
    }
  }
}

}  // namespace
