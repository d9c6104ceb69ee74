// A volume whose samples are kept in their stored type (uint8 ... float32, samples.h) gives the
// mesh its double copy gives, byte for byte: every scheme, intervol / isosurface / decompose, in
// memory and streamed from the typed volume's layers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "level_lift.h"
#include "tptd/layer_source.h"
#include "tptd/mesh_sink.h"
#include "tptd/volume.h"
#include "tptd/volume/stream_mesh.h"
#include "tptd/volume/volume_mesh.h"

namespace tptd::volume {
namespace {

constexpr std::size_t kNx = 9, kNy = 8, kNz = 7;

// A smooth field with noise over [lo, hi] of T, rounded for integer types: saddles in many cells.
template <class T>
Volume typed_volume(double lo, double hi) {
  Volume v;
  v.dims = {kNx, kNy, kNz};
  v.spacing = {0.5, 1, 2};
  v.origin = {-1, 0, 3};
  std::vector<T> s;
  std::uint64_t x = 12345;
  for (std::size_t k = 0; k < kNz; ++k)
    for (std::size_t j = 0; j < kNy; ++j)
      for (std::size_t i = 0; i < kNx; ++i) {
        x = x * 6364136223846793005ull + 1442695040888963407ull;
        const double noise = double(x >> 40) / double(1ull << 24) - 0.5;
        const double f = 0.5 + 0.3 * std::sin(0.9 * double(i)) * std::cos(0.7 * double(j)) +
                         0.15 * std::cos(1.1 * double(k)) + 0.2 * noise;
        double y = lo + (hi - lo) * std::min(1.0, std::max(0.0, f));
        if (std::numeric_limits<T>::is_integer) y = std::round(y);
        s.push_back(T(y));
      }
  v.values = Samples(std::move(s));
  return v;
}

Volume double_copy(const Volume& v) {
  Volume d = v;
  d.values = v.values.to_doubles();
  return d;
}

struct TetAppend final : TetSink {
  TetMesh whole;
  void add(const TetMesh& piece, std::uint64_t) override {
    whole.points.insert(whole.points.end(), piece.points.begin(), piece.points.end());
    whole.point_values.insert(whole.point_values.end(), piece.point_values.begin(),
                              piece.point_values.end());
    whole.tets.insert(whole.tets.end(), piece.tets.begin(), piece.tets.end());
    whole.tet_case.insert(whole.tet_case.end(), piece.tet_case.begin(), piece.tet_case.end());
  }
};

struct TriAppend final : TriSink {
  TriMesh whole;
  void add(const TriMesh& piece, std::uint64_t) override {
    whole.points.insert(whole.points.end(), piece.points.begin(), piece.points.end());
    whole.point_values.insert(whole.point_values.end(), piece.point_values.begin(),
                              piece.point_values.end());
    whole.triangles.insert(whole.triangles.end(), piece.triangles.begin(), piece.triangles.end());
  }
};

void expect_same(const TetMesh& a, const TetMesh& b, const std::string& what) {
  EXPECT_TRUE(a.points == b.points) << what;
  EXPECT_TRUE(a.point_values == b.point_values) << what;
  EXPECT_TRUE(a.tets == b.tets) << what;
  EXPECT_TRUE(a.tet_case == b.tet_case) << what;
}

void expect_same(const TriMesh& a, const TriMesh& b, const std::string& what) {
  EXPECT_TRUE(a.points == b.points) << what;
  EXPECT_TRUE(a.point_values == b.point_values) << what;
  EXPECT_TRUE(a.triangles == b.triangles) << what;
}

const Scheme kSchemes[] = {Scheme::tptd, Scheme::ctd, Scheme::std_single, Scheme::six_fold,
                           Scheme::five_fold};

template <class T>
void expect_typed_meshes_equal_double_ones(const std::string& name, double lo, double hi) {
  const Volume typed = typed_volume<T>(lo, hi);
  ASSERT_EQ(typed.values.bytes(), kNx * kNy * kNz * sizeof(T)) << name;
  const Volume doubles = double_copy(typed);
  ASSERT_EQ(doubles.values.type(), SampleType::float64);
  const double alpha = lo + 0.35 * (hi - lo) + 0.5, beta = lo + 0.65 * (hi - lo) + 0.5;
  const double iso = lo + 0.5 * (hi - lo) + 0.5;
  for (Scheme scheme : kSchemes) {
    const std::string what = name + " " + std::string(to_string(scheme));
    VolumeOptions o;
    o.scheme = scheme;
    o.threads = 2;
    VolumeStats st_typed, st_double;
    const TetMesh iv = interval_volume(typed, alpha, beta, o, &st_typed);
    expect_same(iv, interval_volume(doubles, alpha, beta, o, &st_double), what + " intervol");
    EXPECT_GT(iv.tets.size(), 0u) << what;
    EXPECT_EQ(st_typed.cells_per_case, st_double.cells_per_case) << what;
    const TriMesh is = isosurface(typed, iso, o);
    expect_same(is, isosurface(doubles, iso, o), what + " isosurface");
    EXPECT_GT(is.triangles.size(), 0u) << what;
    expect_same(decompose_volume(typed, o, iso), decompose_volume(doubles, o, iso),
                what + " decompose");

    // Streamed from the typed volume's layers (converted to double slab by slab).
    StreamOptions so;
    so.slab_layers = 2;
    so.magnitude = max_abs_sample(doubles);
    VolumeLayers tet_layers(typed);
    TetAppend tets;
    stream_interval_volume(tet_layers, alpha, beta, o, so, tets);
    expect_same(tets.whole, iv, what + " streamed intervol");
    VolumeLayers tri_layers(typed);
    TriAppend tris;
    stream_isosurface(tri_layers, iso, o, so, tris);
    expect_same(tris.whole, is, what + " streamed isosurface");
  }
}

TEST(TypedSamples, EveryTypeGivesTheMeshesOfItsDoubleCopy) {
  expect_typed_meshes_equal_double_ones<std::uint8_t>("uint8", 0, 255);
  expect_typed_meshes_equal_double_ones<std::int8_t>("int8", -128, 127);
  expect_typed_meshes_equal_double_ones<std::int16_t>("int16", -30000, 30000);
  expect_typed_meshes_equal_double_ones<std::uint16_t>("uint16", 0, 65535);
  expect_typed_meshes_equal_double_ones<std::int32_t>("int32", -2e9, 2e9);
  expect_typed_meshes_equal_double_ones<std::uint32_t>("uint32", 0, 4e9);
  expect_typed_meshes_equal_double_ones<float>("float32", -3.25, 7.5);
}

TEST(TypedSamples, MaxAbsAndChecksReadTheStoredType) {
  const Volume v = typed_volume<std::int16_t>(-30000, 29000);
  const std::vector<double> d = v.values.to_doubles();
  double m = 0;
  for (double x : d) m = std::max(m, std::abs(x));
  EXPECT_EQ(max_abs_sample(v), m);
  EXPECT_NO_THROW(check_volume(v));
  Volume bad = v;
  std::vector<float> f(d.begin(), d.end());
  f[17] = std::numeric_limits<float>::infinity();
  bad.values = Samples(std::move(f));
  EXPECT_THROW(check_volume(bad), std::invalid_argument);
}

}  // namespace
}  // namespace tptd::volume
