// The streaming sweep (stream_mesh.h) against the in-memory one (volume_mesh.h): shared pieces
// concatenated are the in-memory mesh exactly, for every scheme, algorithm, slab height and thread
// count; independent pieces hold the same tets (by their points) in the same order; the source is
// read once, in increasing layer order; a rank's share of slabs is the same pieces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "tptd/layer_source.h"
#include "tptd/mesh_sink.h"
#include "tptd/volume/stream_mesh.h"
#include "tptd/volume/synthetic.h"
#include "tptd/volume/volume_mesh.h"

namespace {

using namespace tptd;
using namespace tptd::volume;

// Serves a Volume's layers and fails the test when a call breaks the read contract or reads a
// layer that was already read.
class CheckedLayers final : public LayerSource {
 public:
  explicit CheckedLayers(const Volume& v) : inner_(v) { grid_ = inner_.grid(); }
  void read_layers(std::size_t k0, std::size_t count, double* out) override {
    EXPECT_GE(k0, next_) << "layer " << k0 << " read again";
    next_ = k0 + count;
    layers_read_ += count;
    inner_.read_layers(k0, count, out);
  }
  std::size_t stored_sample_bytes() const override { return 8; }
  std::size_t layers_read() const { return layers_read_; }

 private:
  VolumeLayers inner_;
  std::size_t next_ = 0, layers_read_ = 0;
};

// max |v| through the streaming pre-pass, 3 layers at a time.
double magnitude_of(const Volume& v) {
  VolumeLayers layers(v);
  return max_abs_sample(layers, 0, v.dims[2], 3);
}

template <class Mesh>
struct Collect {
  Mesh whole;  // shared pieces appended
  std::vector<Mesh> pieces;
  std::uint64_t expected_first = 0;
  bool independent = false;

  void take(const Mesh& piece, std::uint64_t first_vertex) {
    pieces.push_back(piece);
    if (independent) {
      EXPECT_EQ(first_vertex, 0u);
    } else {
      EXPECT_EQ(first_vertex, expected_first);
      expected_first += piece.points.size();
    }
    whole.points.insert(whole.points.end(), piece.points.begin(), piece.points.end());
    whole.point_values.insert(whole.point_values.end(), piece.point_values.begin(),
                              piece.point_values.end());
  }
};

struct TetCollect final : TetSink, Collect<TetMesh> {
  void add(const TetMesh& piece, std::uint64_t first_vertex) override {
    take(piece, first_vertex);
    whole.tets.insert(whole.tets.end(), piece.tets.begin(), piece.tets.end());
    whole.tet_case.insert(whole.tet_case.end(), piece.tet_case.begin(), piece.tet_case.end());
  }
};

struct TriCollect final : TriSink, Collect<TriMesh> {
  void add(const TriMesh& piece, std::uint64_t first_vertex) override {
    take(piece, first_vertex);
    whole.triangles.insert(whole.triangles.end(), piece.triangles.begin(), piece.triangles.end());
  }
};

void expect_same(const TetMesh& a, const TetMesh& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_EQ(a.tets.size(), b.tets.size());
  EXPECT_TRUE(a.points == b.points);
  EXPECT_TRUE(a.point_values == b.point_values);
  EXPECT_TRUE(a.tets == b.tets);
  EXPECT_TRUE(a.tet_case == b.tet_case);
}

void expect_same(const TriMesh& a, const TriMesh& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  EXPECT_TRUE(a.points == b.points);
  EXPECT_TRUE(a.point_values == b.point_values);
  EXPECT_TRUE(a.triangles == b.triangles);
}

// The tets of independent pieces, each as its 4 points: the same sequence as the in-memory mesh's.
void expect_same_tets_by_points(const TetMesh& whole, const std::vector<TetMesh>& pieces) {
  std::size_t t = 0;
  for (const auto& p : pieces)
    for (std::size_t e = 0; e < p.tets.size(); ++e, ++t) {
      ASSERT_LT(t, whole.tets.size());
      for (int q = 0; q < 4; ++q) {
        ASSERT_EQ(p.points[p.tets[e][q]], whole.points[whole.tets[t][q]]) << "tet " << t;
        ASSERT_EQ(p.point_values[p.tets[e][q]], whole.point_values[whole.tets[t][q]]);
      }
      ASSERT_EQ(p.tet_case[e], whole.tet_case[t]);
    }
  EXPECT_EQ(t, whole.tets.size());
}

const Scheme kSchemes[] = {Scheme::tptd, Scheme::ctd, Scheme::std_single, Scheme::six_fold,
                           Scheme::five_fold};

struct Input {
  const char* name;
  std::size_t n;
  double alpha, beta, w;
};
const Input kInputs[] = {{"random", 9, 0.4, 0.6, 0.5},
                         {"marschner-lobb", 12, 0.3, 0.6, 0.5},
                         {"dumbbell", 11, -0.15, -0.01, -0.05}};

TEST(StreamMesh, SharedPiecesConcatenateToTheInMemoryIntervalVolume) {
  for (const Input& in : kInputs) {
    const Volume v = make_synthetic(in.name, in.n, 3);
    for (Scheme scheme : kSchemes)
      for (unsigned threads : {1u, 2u}) {
        VolumeOptions o;
        o.scheme = scheme;
        o.threads = threads;
        VolumeStats ref_stats;
        const TetMesh ref = interval_volume(v, in.alpha, in.beta, o, &ref_stats);
        for (std::size_t h : {1, 2, 3, 5, 100}) {
          SCOPED_TRACE(std::string(in.name) + " " + std::to_string(int(scheme)) + " threads " +
                       std::to_string(threads) + " slab " + std::to_string(h));
          CheckedLayers source(v);
          StreamOptions s;
          s.slab_layers = h;
          s.magnitude = magnitude_of(v);
          TetCollect sink;
          const StreamStats st = stream_interval_volume(source, in.alpha, in.beta, o, s, sink);
          expect_same(sink.whole, ref);
          EXPECT_EQ(st.pieces, slab_count(source.grid(), h));
          EXPECT_EQ(st.volume.cells, ref_stats.cells);
          EXPECT_EQ(st.volume.cells_met, ref_stats.cells_met);
          EXPECT_EQ(st.volume.cells_per_case, ref_stats.cells_per_case);
          EXPECT_EQ(st.volume.pyramid_fixes, ref_stats.pyramid_fixes);
          EXPECT_EQ(st.volume.tets, ref_stats.tets);
          EXPECT_EQ(st.volume.vertices, ref_stats.vertices);
          EXPECT_EQ(source.layers_read(), v.dims[2]);  // each layer once
        }
      }
  }
}

TEST(StreamMesh, SharedPiecesConcatenateToTheInMemoryIsosurfaceAndDecomposition) {
  for (const Input& in : kInputs) {
    const Volume v = make_synthetic(in.name, in.n, 5);
    for (Scheme scheme : kSchemes)
      for (std::size_t h : {1, 4}) {
        SCOPED_TRACE(std::string(in.name) + " " + std::to_string(int(scheme)) + " slab " +
                     std::to_string(h));
        VolumeOptions o;
        o.scheme = scheme;
        o.threads = 2;
        StreamOptions s;
        s.slab_layers = h;
        s.magnitude = magnitude_of(v);
        CheckedLayers iso_source(v);
        TriCollect tris;
        stream_isosurface(iso_source, in.w, o, s, tris);
        expect_same(tris.whole, isosurface(v, in.w, o));
        CheckedLayers dec_source(v);
        TetCollect tets;
        stream_decompose_volume(dec_source, in.w, o, s, tets);
        expect_same(tets.whole, decompose_volume(v, o, in.w));
      }
  }
}

TEST(StreamMesh, IndependentPiecesHoldTheSameTetsAndSplitOverRanksAlike) {
  const Volume v = make_synthetic("random", 10, 7);
  for (Scheme scheme : {Scheme::tptd, Scheme::ctd}) {
    VolumeOptions o;
    o.scheme = scheme;
    const TetMesh ref = interval_volume(v, 0.3, 0.55, o);
    StreamOptions s;
    s.slab_layers = 2;
    s.independent_pieces = true;
    s.magnitude = magnitude_of(v);
    CheckedLayers source(v);
    TetCollect all;
    all.independent = true;
    stream_interval_volume(source, 0.3, 0.55, o, s, all);
    expect_same_tets_by_points(ref, all.pieces);
    // Two "ranks": slabs [0, 2) and [2, 5) give the same pieces as the one sweep.
    std::vector<TetMesh> split;
    for (auto [first, end] : {std::pair<std::size_t, std::size_t>{0, 2}, {2, 5}}) {
      StreamOptions r = s;
      r.first_slab = first;
      r.end_slab = end;
      CheckedLayers rank_source(v);
      TetCollect rank;
      rank.independent = true;
      stream_interval_volume(rank_source, 0.3, 0.55, o, r, rank);
      split.insert(split.end(), rank.pieces.begin(), rank.pieces.end());
    }
    ASSERT_EQ(split.size(), all.pieces.size());
    for (std::size_t p = 0; p < split.size(); ++p) expect_same(split[p], all.pieces[p]);
  }
}

TEST(StreamMesh, RefusesAMissingMagnitudeAndAZeroSlab) {
  const Volume v = make_synthetic("sphere", 6);
  VolumeLayers source(v);
  TetCollect sink;
  StreamOptions s;  // magnitude NaN
  EXPECT_THROW(stream_interval_volume(source, -0.1, 0.1, {}, s, sink), std::invalid_argument);
  s.magnitude = 1;
  s.slab_layers = 0;
  EXPECT_THROW(stream_interval_volume(source, -0.1, 0.1, {}, s, sink), std::invalid_argument);
  // An infinite interval needs no magnitude: the lift has no level.
  StreamOptions none;
  VolumeLayers again(v);
  EXPECT_NO_THROW(stream_interval_volume(again, -INFINITY, INFINITY, {}, none, sink));
}

TEST(StreamMesh, SlabHeightFitsTheMemoryBudget) {
  VolumeGrid g;
  g.dims = {100, 100, 1000};
  // 3 fixed layers + h layers of (8 + 100) bytes per sample.
  const std::size_t h = slab_layers_for(g, 3 * 80000 + 10 * 1080000, 100);
  EXPECT_EQ(h, 10u);
  EXPECT_EQ(slab_layers_for(g, 1000, 100), 0u);
  EXPECT_EQ(slab_layers_for(g, std::size_t(1) << 40, 100), 999u);  // never more than the layers
  EXPECT_EQ(slab_count(g, 10), 100u);
  EXPECT_EQ(slab_count(g, 7), 143u);
}

}  // namespace

namespace {

TEST(SyntheticLayers, ServeTheSamplesOfMakeSynthetic) {
  for (const auto& info : tptd::volume::synthetic_volumes()) {
    const tptd::Volume v = tptd::volume::make_synthetic(info.name, 7, 11);
    const auto layers = tptd::volume::synthetic_layers(info.name, 7, 11);
    EXPECT_EQ(layers->grid().dims, v.dims);
    EXPECT_EQ(layers->grid().spacing, v.spacing);
    EXPECT_EQ(layers->grid().origin, v.origin);
    std::vector<double> got(7 * 7 * 3);
    layers->read_layers(2, 3, got.data());
    EXPECT_TRUE(std::equal(got.begin(), got.end(), v.values.begin() + 2 * 49)) << info.name;
    EXPECT_THROW(layers->read_layers(5, 3, got.data()), std::out_of_range);
  }
  EXPECT_THROW(tptd::volume::synthetic_layers("nope", 7), std::invalid_argument);
}

}  // namespace
