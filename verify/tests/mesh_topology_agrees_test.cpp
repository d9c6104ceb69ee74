// mesh_topology (counted per vertex, on any number of threads) against the global-sort algorithm
// it replaced (mesh_topology_reference.h): every count, chi and the Betti numbers the same, on
// random soups with equal points, degenerate, duplicate and non-manifold elements, on our
// interval volumes and isosurfaces, and on those with elements removed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "mesh_topology_reference.h"
#include "tptd/decomposition.h"
#include "tptd/verify/mesh_topology.h"
#include "tptd/volume/synthetic.h"
#include "tptd/volume/volume_mesh.h"

using namespace tptd;
using namespace tptd::verify;

namespace {

std::string describe(const MeshTopology& m) {
  return "claimed " + std::to_string(m.betti_claimed) + " betti " + std::to_string(m.betti.b0) +
         " " + std::to_string(m.betti.b1) + " " + std::to_string(m.betti.b2) + " chi " +
         std::to_string(m.chi) + " V " + std::to_string(m.vertices) + " dupV " +
         std::to_string(m.duplicate_vertices) + " unused " + std::to_string(m.unused_vertices) +
         " E " + std::to_string(m.edges) + " F " + std::to_string(m.triangles) + " T " +
         std::to_string(m.tets) + " degenerate " + std::to_string(m.degenerate_elements) +
         " duplicate " + std::to_string(m.duplicate_elements) + " bE " +
         std::to_string(m.boundary_edges) + " nmE " + std::to_string(m.non_manifold_edges) +
         " bF " + std::to_string(m.boundary_triangles) + " nmF " +
         std::to_string(m.non_manifold_triangles) + " nmV " +
         std::to_string(m.non_manifold_vertices) + " inverted " + std::to_string(m.inverted_tets) +
         " flat " + std::to_string(m.flat_tets) + " bad " + std::to_string(m.bad_indices) +
         " nonfinite " + std::to_string(m.non_finite_points) + " why " + m.why_not;
}

// What the meshes compared so far had: so that a test shows it covered each kind of flaw.
struct Seen {
  int duplicate_vertices = 0, degenerate = 0, duplicates = 0, non_manifold = 0, claimed = 0;
  int inverted_or_flat = 0, boundary = 0;
};

template <class Mesh>
void expect_agrees(const Mesh& mesh, const std::string& what, Seen& seen) {
  const MeshTopology ref = reference::reference_mesh_topology(mesh);
  const std::string want = describe(ref);
  for (unsigned threads : {1u, 2u, 3u, 0u})
    EXPECT_EQ(describe(mesh_topology(mesh, threads)), want) << what << ", threads " << threads;
  seen.duplicate_vertices += ref.duplicate_vertices > 0;
  seen.degenerate += ref.degenerate_elements > 0;
  seen.duplicates += ref.duplicate_elements > 0;
  seen.non_manifold +=
      ref.non_manifold_vertices + ref.non_manifold_edges + ref.non_manifold_triangles > 0;
  seen.claimed += ref.betti_claimed;
  seen.inverted_or_flat += ref.inverted_tets + ref.flat_tets > 0;
  seen.boundary += ref.boundary_edges + ref.boundary_triangles > 0;
}

// Points on a small grid (so that many coincide), some written as -0.
std::vector<Point3> grid_points(std::mt19937& rng, std::size_t n, int side) {
  std::uniform_int_distribution<int> c(0, side - 1);
  std::bernoulli_distribution negative_zero(0.3);
  std::vector<Point3> pts(n);
  for (Point3& p : pts)
    for (double& x : p) {
      x = c(rng);
      if (x == 0 && negative_zero(rng)) x = -0.0;
    }
  return pts;
}

// A random element: either any indices (often degenerate once points merge), or a copy of an
// earlier one with its vertices permuted (a duplicate), or one sharing a face with an earlier one.
template <std::size_t N>
std::array<std::uint32_t, N> random_element(
    std::mt19937& rng, std::size_t points,
    const std::vector<std::array<std::uint32_t, N>>& so_far) {
  std::uniform_int_distribution<std::uint32_t> pick(0, std::uint32_t(points - 1));
  std::array<std::uint32_t, N> e;
  for (auto& v : e) v = pick(rng);
  const int kind = std::uniform_int_distribution<int>(0, 3)(rng);
  if (!so_far.empty() && kind > 0) {
    const auto& old = so_far[std::uniform_int_distribution<std::size_t>(0, so_far.size() - 1)(rng)];
    if (kind == 1) {
      e = old;
      std::shuffle(e.begin(), e.end(), rng);
    } else {
      for (std::size_t k = 0; k + 1 < N; ++k) e[k] = old[k];
    }
  }
  return e;
}

TEST(MeshTopologyAgrees, RandomTetSoups) {
  std::mt19937 rng(11);
  Seen seen;
  for (int round = 0; round < 300; ++round) {
    TetMesh m;
    const std::size_t n = std::uniform_int_distribution<std::size_t>(4, 40)(rng);
    m.points = grid_points(rng, n, round % 2 ? 3 : 6);
    const int tets = std::uniform_int_distribution<int>(1, 60)(rng);
    for (int t = 0; t < tets; ++t) m.tets.push_back(random_element(rng, n, m.tets));
    expect_agrees(m, "tet soup " + std::to_string(round), seen);
  }
  EXPECT_GT(seen.duplicate_vertices, 100);
  EXPECT_GT(seen.degenerate, 100);
  EXPECT_GT(seen.duplicates, 100);
  EXPECT_GT(seen.non_manifold, 100);
  EXPECT_GT(seen.inverted_or_flat, 100);
  EXPECT_GT(seen.claimed, 0);
}

TEST(MeshTopologyAgrees, RandomTriangleSoups) {
  std::mt19937 rng(12);
  Seen seen;
  for (int round = 0; round < 300; ++round) {
    TriMesh m;
    const std::size_t n = std::uniform_int_distribution<std::size_t>(3, 40)(rng);
    m.points = grid_points(rng, n, round % 2 ? 3 : 6);
    const int tris = std::uniform_int_distribution<int>(1, 80)(rng);
    for (int t = 0; t < tris; ++t) m.triangles.push_back(random_element(rng, n, m.triangles));
    expect_agrees(m, "triangle soup " + std::to_string(round), seen);
  }
  EXPECT_GT(seen.duplicate_vertices, 100);
  EXPECT_GT(seen.degenerate, 100);
  EXPECT_GT(seen.duplicates, 100);
  EXPECT_GT(seen.non_manifold, 100);
  EXPECT_GT(seen.claimed, 0);
}

TEST(MeshTopologyAgrees, BadInputStopsBothAlike) {
  Seen seen;
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.tets = {{0, 1, 2, 4}};
  expect_agrees(m, "index out of range", seen);
  m.tets = {{0, 1, 2, 3}};
  m.points[2][1] = std::nan("");
  expect_agrees(m, "NaN", seen);
  TriMesh s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  s.triangles = {{0, 1, 3}};
  expect_agrees(s, "triangle index out of range", seen);
}

// Drops about 2% of the elements: holes, pinched vertices and edges.
template <class Element>
std::vector<Element> thinned(const std::vector<Element>& elements, std::mt19937& rng) {
  std::bernoulli_distribution drop(0.02);
  std::vector<Element> out;
  for (const Element& e : elements)
    if (!drop(rng)) out.push_back(e);
  return out;
}

TEST(MeshTopologyAgrees, OurIntervalVolumesAndIsosurfaces) {
  std::mt19937 rng(13);
  Seen seen;
  for (const volume::SyntheticInfo& info : volume::synthetic_volumes()) {
    const Volume v = volume::make_synthetic(info.name, 10, 3);
    for (Scheme scheme : {Scheme::tptd, Scheme::std_single}) {
      volume::VolumeOptions o;
      o.scheme = scheme;
      const std::string what = std::string(info.name) + " " + std::string(to_string(scheme));
      TetMesh iv = volume::interval_volume(v, info.alpha, info.beta, o);
      expect_agrees(iv, what + " interval volume", seen);
      iv.tets = thinned(iv.tets, rng);
      expect_agrees(iv, what + " interval volume, thinned", seen);
      TriMesh iso = volume::isosurface(v, std::isfinite(info.alpha) ? info.alpha : info.beta, o);
      expect_agrees(iso, what + " isosurface", seen);
      iso.triangles = thinned(iso.triangles, rng);
      expect_agrees(iso, what + " isosurface, thinned", seen);
    }
  }
  EXPECT_GT(seen.claimed, 10);
  EXPECT_GT(seen.non_manifold, 5);  // thinning pinches
  EXPECT_GT(seen.boundary, 10);
}

}  // namespace

namespace {

// Meshes large enough that every pass is split among the threads (4096 vertices and 32768 tets
// per chunk: at least two chunks each), thinned so that the links and counts are not all clean.
TEST(MeshTopologyAgrees, MeshesSplitAmongThreads) {
  std::mt19937 rng(14);
  Seen seen;
  const Volume v = volume::make_synthetic("random", 13, 5);
  volume::VolumeOptions o;
  TetMesh iv = volume::interval_volume(v, 0.3, 0.6, o);
  ASSERT_GT(iv.points.size(), 2u * 4096);
  ASSERT_GT(iv.tets.size(), 2u * 32768);
  expect_agrees(iv, "random 13 interval volume", seen);
  iv.tets = thinned(iv.tets, rng);
  expect_agrees(iv, "random 13 interval volume, thinned", seen);
  TriMesh iso = volume::isosurface(v, 0.5, o);
  ASSERT_GT(iso.points.size(), 2u * 4096);
  expect_agrees(iso, "random 13 isosurface", seen);
  iso.triangles = thinned(iso.triangles, rng);
  expect_agrees(iso, "random 13 isosurface, thinned", seen);
  EXPECT_EQ(seen.claimed, 2);
  EXPECT_EQ(seen.non_manifold, 2);
}

// One vertex in hundreds of elements (a cone over a fan): the per-vertex tables and the link's
// union-find grow past their small sizes.
TEST(MeshTopologyAgrees, HighDegreeVertices) {
  Seen seen;
  TetMesh cone;
  TriMesh fan;
  const int n = 700;
  cone.points = {{0, 0, 1}, {0, 0, 0}};
  fan.points = {{0, 0, 0}};
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    cone.points.push_back({std::cos(a), std::sin(a), 0});
    fan.points.push_back({std::cos(a), std::sin(a), 0});
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    cone.tets.push_back({0, 1, 2 + i, 2 + j});
    fan.triangles.push_back({0, 1 + i, 1 + j});
  }
  expect_agrees(cone, "cone over a 700-gon", seen);
  expect_agrees(fan, "700-gon fan", seen);
  cone.tets.push_back(cone.tets[5]);  // a duplicate and a pinch: still agree
  fan.triangles.push_back({0, 3, 300});
  expect_agrees(cone, "cone with a duplicate", seen);
  expect_agrees(fan, "fan with a chord triangle", seen);
  EXPECT_EQ(seen.claimed, 2);
  EXPECT_EQ(seen.duplicates, 1);
}

}  // namespace
