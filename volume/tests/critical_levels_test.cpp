// Critical levels (docs/volumes.md, "Critical values"): on integer data an isovalue k + 1/2 is
// often exactly a face saddle value and k a sample value. The meshes there must be clean (no two
// points at the same coordinates, no zero-area triangle or zero-volume tet, every edge in at most
// two triangles, every triangle in at most two tets) and be the meshes of the side just below
// the level: the same elements, vertex for vertex, as at a regular value a little below it.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "mesh_checks.h"
#include "tptd/volume/volume_mesh.h"

namespace {

using namespace tptd;
using namespace tptd::volume;

const Scheme kSchemes[] = {Scheme::five_fold, Scheme::six_fold, Scheme::tptd, Scheme::std_single,
                           Scheme::ctd};

// CT-like integer data: a smooth integer field plus small integer noise, so that neighbouring
// samples differ by 0, 1 or 2 and many faces have corners k + 1, k, k + 1, k (saddle value
// k + 1/2) or k, k, k + 1, k (sample values at k).
Volume integer_volume(std::uint64_t seed) {
  Volume v;
  v.dims = {11, 10, 9};
  v.origin = {-3.25, 7.5, 100};
  v.spacing = {0.7, 1.0, 1.3};
  v.values.resize(v.dims[0] * v.dims[1] * v.dims[2]);
  std::uint64_t x = seed;
  for (std::size_t k = 0; k < v.dims[2]; ++k)
    for (std::size_t j = 0; j < v.dims[1]; ++j)
      for (std::size_t i = 0; i < v.dims[0]; ++i) {
        x = x * 6364136223846793005ull + 1442695040888963407ull;
        const double smooth = 150 + 2 * std::sin(0.6 * double(i)) + 1.5 * std::cos(0.5 * double(j));
        v.values.doubles()[v.index(i, j, k)] = std::round(smooth) + double((x >> 33) % 3) - 1;
      }
  return v;
}

// No two points with equal coordinates.
std::size_t duplicate_points(const std::vector<Point3>& points) {
  std::set<Point3> seen(points.begin(), points.end());
  return points.size() - seen.size();
}

struct SurfaceReport {
  std::size_t duplicate_points = 0, zero_area = 0, overshared_edges = 0, unmatched_edges = 0;
};

SurfaceReport check_surface(const TriMesh& m, const Volume& v) {
  SurfaceReport r;
  r.duplicate_points = duplicate_points(m.points);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : m.triangles) {
    const Point3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
    const Point3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n0 = u[1] * w[2] - u[2] * w[1], n1 = u[2] * w[0] - u[0] * w[2],
                 n2 = u[0] * w[1] - u[1] * w[0];
    if (n0 == 0 && n1 == 0 && n2 == 0) ++r.zero_area;
    for (int q = 0; q < 3; ++q) ++directed[{t[q], t[(q + 1) % 3]}];
  }
  // Each directed edge once and, off the box, its reverse once: every edge in at most two
  // triangles, consistently oriented.
  for (const auto& [e, n] : directed) {
    if (n != 1) ++r.overshared_edges;
    if (directed.count({e.second, e.first})) continue;
    if (!tptd::test::on_box_plane(v, m.points[e.first], m.points[e.second], m.points[e.second]))
      ++r.unmatched_edges;
  }
  return r;
}

// A regular value just below a level of this data: its face saddle values are rationals with
// denominators below 20, so nothing lies in [level - 2^-30, level) but possibly a body saddle,
// which the element-for-element comparison below would show.
double just_below(double level) {
  return level - std::ldexp(1.0, -30);
}

TEST(CriticalLevels, IsosurfacesAtSaddleAndSampleValuesAreCleanAndTheSideBelow) {
  const Volume v = integer_volume(7);
  for (double w : {150.5, 151.0, 149.5, 152.0}) {
    for (Scheme s : kSchemes) {
      VolumeOptions o;
      o.scheme = s;
      VolumeStats stats;
      const TriMesh m = isosurface(v, w, o, &stats);
      const std::string what = std::string(to_string(s)) + " at " + std::to_string(w);
      ASSERT_GT(m.triangles.size(), 100u) << what;
      const SurfaceReport r = check_surface(m, v);
      EXPECT_EQ(r.duplicate_points, 0u) << what;
      EXPECT_EQ(r.zero_area, 0u) << what;
      EXPECT_EQ(r.overshared_edges, 0u) << what;
      EXPECT_EQ(r.unmatched_edges, 0u) << what;
      const TriMesh below = isosurface(v, just_below(w), o);
      EXPECT_EQ(m.triangles, below.triangles) << what;
      EXPECT_EQ(m.points.size(), below.points.size()) << what;
      for (double f : m.point_values) EXPECT_EQ(f, w) << what;
    }
  }
}

TEST(CriticalLevels, IntervalVolumesWithCriticalBoundsAreCleanAndTheSideBelow) {
  const Volume v = integer_volume(11);
  const double inf = INFINITY;
  for (auto [a, b] : {std::pair{150.5, 152.0}, std::pair{149.0, 150.5}, std::pair{150.0, 151.0},
                      std::pair{-inf, 150.5}, std::pair{151.0, inf}, std::pair{150.5, 151.5}}) {
    for (Scheme s : kSchemes) {
      VolumeOptions o;
      o.scheme = s;
      const TetMesh m = interval_volume(v, a, b, o);
      const std::string what =
          std::string(to_string(s)) + " on [" + std::to_string(a) + ", " + std::to_string(b) + "]";
      ASSERT_GT(m.tets.size(), 100u) << what;
      EXPECT_EQ(duplicate_points(m.points), 0u) << what;
      tptd::test::expect_conforming(m, v, a, b, what);  // positive volumes, <= 2 tets per face
      const TetMesh below = interval_volume(v, std::isinf(a) ? a : just_below(a),
                                            std::isinf(b) ? b : just_below(b), o);
      EXPECT_EQ(m.tets, below.tets) << what;
      EXPECT_EQ(m.points.size(), below.points.size()) << what;
    }
  }
}

// Near-critical levels (finding C1): one ulp either side of a level that is a face saddle value,
// the saddles are within rounding of the level; the meshes are clean too, and one ulp below it is
// the same mesh as the side below.
TEST(CriticalLevels, IsosurfacesAnUlpFromSaddleValuesAreClean) {
  const Volume v = integer_volume(7);
  for (double level : {150.5, 149.5}) {
    for (double w : {std::nextafter(level, -INFINITY), std::nextafter(level, INFINITY)}) {
      for (Scheme s : {Scheme::tptd, Scheme::std_single}) {
        VolumeOptions o;
        o.scheme = s;
        const TriMesh m = isosurface(v, w, o);
        const std::string what = std::string(to_string(s)) + " at " + std::to_string(w);
        const SurfaceReport r = check_surface(m, v);
        EXPECT_EQ(r.duplicate_points, 0u) << what;
        EXPECT_EQ(r.zero_area, 0u) << what;
        EXPECT_EQ(r.overshared_edges, 0u) << what;
        EXPECT_EQ(r.unmatched_edges, 0u) << what;
        if (w < level) {
          EXPECT_EQ(m.triangles, isosurface(v, level, o).triangles) << what;
        }
      }
    }
  }
}

// The lift moves cut points only: a vertex at a level keeps its value in the output.
TEST(CriticalLevels, VerticesAtALevelKeepTheirValues) {
  Volume v;
  v.dims = {2, 2, 2};
  v.values = {1, 0, 0, 1, 1, 1, 1, 1};  // corners at beta = 1 and below alpha = 0.5
  const TetMesh m = interval_volume(v, 0.5, 1.0, VolumeOptions{});
  std::set<double> values(m.point_values.begin(), m.point_values.end());
  EXPECT_EQ(values, (std::set<double>{0.5, 1.0}));
  EXPECT_EQ(duplicate_points(m.points), 0u);
  // [0.5, 1 - eps]: the corners at 1 are outside, so no tet has a corner as a vertex.
  for (const Point3& p : m.points) {
    bool corner = true;
    for (double x : p) corner = corner && (x == 0 || x == 1);
    EXPECT_FALSE(corner) << p[0] << " " << p[1] << " " << p[2];
  }
}

}  // namespace

namespace {

// The rule the volume commands warn by (and fuzz --volumes counts failures by): the interval is
// narrower than 2^-40 of max(m, |alpha|, |beta|).
TEST(CriticalLevels, IntervalNarrowerThanDoublesResolveIsRelativeToTheLargestMagnitude) {
  using tptd::volume::interval_narrower_than_doubles_resolve;
  EXPECT_TRUE(interval_narrower_than_doubles_resolve(1, 0, 0x1p-41));
  EXPECT_FALSE(interval_narrower_than_doubles_resolve(1, 0, 0x1p-39));
  EXPECT_TRUE(interval_narrower_than_doubles_resolve(0, 1, 1 + 0x1p-52));  // the levels' size
  EXPECT_TRUE(interval_narrower_than_doubles_resolve(1.7976931348623157e308, 1.5, 4.25));
  EXPECT_FALSE(interval_narrower_than_doubles_resolve(255, 83.37, 83.63));  // ch2's thin one
  EXPECT_FALSE(interval_narrower_than_doubles_resolve(1, 0, INFINITY));
  EXPECT_FALSE(interval_narrower_than_doubles_resolve(1, -INFINITY, 0));
}

}  // namespace
