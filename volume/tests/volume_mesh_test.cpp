// Whole volumes: every scheme gives one conforming mesh; interval volumes tile; determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mesh_checks.h"
#include "tptd/volume/synthetic.h"
#include "tptd/volume/volume_mesh.h"

namespace {

using namespace tptd;
using namespace tptd::volume;
using tptd::test::box_volume;
using tptd::test::expect_conforming;

const Scheme kSchemes[] = {Scheme::five_fold, Scheme::six_fold, Scheme::tptd, Scheme::std_single,
                           Scheme::ctd};

struct Case {
  const char* name;
  std::size_t n;
  double alpha, beta;
};
const Case kCases[] = {
    {"random", 9, 0.4, 0.6},   {"random", 7, 0.45, 0.5},           {"dumbbell", 24, -0.15, -0.01},
    {"tangle", 20, -0.5, 0.5}, {"marschner-lobb", 20, 0.45, 0.55}, {"sphere", 12, -INFINITY, 0.0}};

TEST(VolumeMesh, DecomposeConformsAndFillsTheBox) {
  for (const auto& c : kCases) {
    const Volume v = make_synthetic(c.name, c.n);
    for (Scheme s : kSchemes) {
      VolumeOptions o;
      o.scheme = s;
      const double iso = s == Scheme::std_single || s == Scheme::ctd ? c.beta : NAN;
      VolumeStats st;
      const TetMesh m = decompose_volume(v, o, iso, &st);
      const std::string what = std::string(c.name) + " " + std::string(to_string(s));
      tptd::test::MeshReport r;
      expect_conforming(m, v, NAN, NAN, what, &r);
      EXPECT_NEAR(r.volume, box_volume(v), 1e-9 * box_volume(v)) << what;
      EXPECT_EQ(st.tets, m.tets.size());
      EXPECT_EQ(st.cells_met, st.cells) << what;
      if (s == Scheme::five_fold) {
        EXPECT_EQ(m.tets.size(), 5 * st.cells);
      }
      if (s == Scheme::six_fold) {
        EXPECT_EQ(m.tets.size(), 6 * st.cells);
      }
      // Corners are shared: at least one point per sample.
      EXPECT_GE(m.points.size(), v.values.size()) << what;
    }
  }
}

TEST(VolumeMesh, IntervalVolumesConformAndSplitTheBox) {
  for (const auto& c : kCases) {
    const Volume v = make_synthetic(c.name, c.n);
    for (Scheme s : kSchemes) {
      VolumeOptions o;
      o.scheme = s;
      const std::string what = std::string(c.name) + " " + std::string(to_string(s));
      VolumeStats st;
      const TetMesh m = interval_volume(v, c.alpha, c.beta, o, &st);
      tptd::test::MeshReport r;
      expect_conforming(m, v, c.alpha, c.beta, what, &r);
      EXPECT_GT(m.tets.size(), 0u) << what;
      if (s == Scheme::std_single || s == Scheme::ctd) {
        // STD cells where no candidate matched TPTD's sign components (reported in the stats).
        EXPECT_LE(st.std_unmatched * 100, st.cells_met) << what;
      }
      if (s == Scheme::five_fold || s == Scheme::six_fold || s == Scheme::tptd) {
        // Below + inside + above = the box (one decomposition for all three).
        double total = r.volume;
        if (std::isfinite(c.alpha)) {
          const TetMesh lo = interval_volume(v, -INFINITY, c.alpha, o);
          total += tptd::test::check_tet_mesh(lo, v, -INFINITY, c.alpha).volume;
        }
        if (std::isfinite(c.beta)) {
          const TetMesh hi = interval_volume(v, c.beta, INFINITY, o);
          total += tptd::test::check_tet_mesh(hi, v, c.beta, INFINITY).volume;
        }
        EXPECT_NEAR(total, box_volume(v), 1e-9 * box_volume(v)) << what;
      }
      // Every value inside the interval.
      for (double f : m.point_values) {
        EXPECT_GE(f, c.alpha) << what;
        EXPECT_LE(f, c.beta) << what;
      }
    }
  }
}

TEST(VolumeMesh, CtdNeedsPyramidFixesOnRandomData) {
  const Volume v = make_synthetic("random", 16);
  VolumeOptions o;
  o.scheme = Scheme::ctd;
  VolumeStats st;
  const TetMesh m = interval_volume(v, 0.45, 0.55, o, &st);
  EXPECT_GT(st.pyramid_fixes, 0u);
  EXPECT_GT(st.cells_per_case[1] + st.cells_per_case[2] + st.cells_per_case[3], 0u);
  EXPECT_GT(st.cells_per_case[kStdCaseBase + 2], 0u);
  expect_conforming(m, v, 0.45, 0.55, "ctd random 16");
}

TEST(VolumeMesh, ExactSampleValuesAtTheInterval) {
  // Integer data with the interval on sample values: vertices exactly at alpha / beta.
  Volume v;
  v.dims = {9, 8, 7};
  v.values.resize(9 * 8 * 7);
  std::uint64_t x = 12345;
  for (double& f : v.values) {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    f = double((x >> 33) % 5);
  }
  for (Scheme s : kSchemes) {
    VolumeOptions o;
    o.scheme = s;
    for (auto [a, b] : {std::pair{1.0, 3.0}, std::pair{2.0, 2.5}, std::pair{-double(INFINITY), 2.0},
                        std::pair{3.0, double(INFINITY)}}) {
      const TetMesh m = interval_volume(v, a, b, o);
      const std::string what = std::string(to_string(s)) + " integer data";
      const auto r = tptd::test::check_tet_mesh(m, v, a, b);
      EXPECT_EQ(r.overshared, 0u) << what;
      EXPECT_EQ(r.bad_boundary, 0u) << what;
      EXPECT_EQ(r.unused_points, 0u) << what;
      // Saddles that round onto a cell edge or onto each other in such data gave flat tets before
      // the core's body-saddle boundary tolerance; none now.
      EXPECT_EQ(r.nonpositive, 0u) << what << " (smallest " << r.min_volume << ")";
    }
  }
}

TEST(VolumeMesh, SphereIntervalVolumeConvergesToTheBall) {
  const double exact = 4.0 / 3.0 * std::numbers::pi * 0.6 * 0.6 * 0.6;
  double previous = INFINITY;
  for (std::size_t n : {9, 17, 33, 65}) {
    const Volume v = make_synthetic("sphere", n);
    VolumeOptions o;
    o.scheme = Scheme::tptd;
    o.threads = 2;
    const TetMesh m = interval_volume(v, -INFINITY, 0.0, o);
    const double err = std::abs(tptd::test::check_tet_mesh(m, v, -INFINITY, 0).volume - exact);
    EXPECT_LT(err, previous) << n;
    previous = err;
  }
  EXPECT_LT(previous / exact, 2e-3);
}

TEST(VolumeMesh, ThreadCountDoesNotChangeTheResult) {
  for (const auto& c : {kCases[0], kCases[2], kCases[3]}) {
    const Volume v = make_synthetic(c.name, c.n);
    for (Scheme s : kSchemes) {
      VolumeOptions o1, o2, o3;
      o1.scheme = o2.scheme = o3.scheme = s;
      o2.threads = 2;
      o3.threads = 5;
      const TetMesh a = interval_volume(v, c.alpha, c.beta, o1);
      const TetMesh b = interval_volume(v, c.alpha, c.beta, o2);
      const TetMesh d = interval_volume(v, c.alpha, c.beta, o3);
      EXPECT_EQ(a.points, b.points);
      EXPECT_EQ(a.point_values, b.point_values);
      EXPECT_EQ(a.tets, b.tets);
      EXPECT_EQ(a.tet_case, b.tet_case);
      EXPECT_EQ(a.points, d.points);
      EXPECT_EQ(a.tets, d.tets);
      const TriMesh ta = isosurface(v, c.beta, o1), tb = isosurface(v, c.beta, o3);
      EXPECT_EQ(ta.points, tb.points);
      EXPECT_EQ(ta.triangles, tb.triangles);
    }
  }
}

TEST(VolumeMesh, BadArguments) {
  const Volume v = make_synthetic("random", 4);
  VolumeOptions o;
  EXPECT_THROW(interval_volume(v, 1, 0, o), std::invalid_argument);
  EXPECT_THROW(interval_volume(v, NAN, 0, o), std::invalid_argument);
  EXPECT_EQ(interval_volume(v, 0.5, 0.5, o).tets.size(), 0u);
  Volume bad = v;
  bad.values.doubles()[5] = NAN;
  EXPECT_THROW(interval_volume(bad, 0, 1, o), std::invalid_argument);
  Volume flat = v;
  flat.dims = {4, 16, 1};
  EXPECT_THROW(decompose_volume(flat, o), std::invalid_argument);
  EXPECT_THROW(make_synthetic("nope", 8), std::invalid_argument);
}

}  // namespace
