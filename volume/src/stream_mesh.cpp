#include "tptd/volume/stream_mesh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "decompose_cells.h"
#include "grid_sweep.h"
#include "interval_cells.h"
#include "isosurface_cells.h"

// The slab loop: slab s sweeps cell layers [s h, (s + 1) h) with the samples of layers
// s h - 1 .. (s + 1) h + 1 (the cells below and above are the forced faces' neighbours), kept in
// one buffer whose overlap with the previous slab's is moved to its front, not read again.
namespace tptd::volume {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

Volume grid_of(const LayerSource& source) {
  Volume grid;  // no values: the samples come through the slab's window
  grid.dims = source.grid().dims;
  grid.spacing = source.grid().spacing;
  grid.origin = source.grid().origin;
  check_grid(grid);
  return grid;
}

// The samples of the slabs, read in increasing layer order.
class SlabSamples {
 public:
  SlabSamples(LayerSource& source, std::size_t slab_layers)
      : source_(source),
        plane_(source.grid().dims[0] * source.grid().dims[1]),
        buffer_((slab_layers + 3) * plane_) {}

  // The window for cell layers [c0, c1), reading what the previous window did not hold.
  SampleWindow load(std::size_t c0, std::size_t c1, double& seconds) {
    const std::size_t nz = source_.grid().dims[2];
    const std::size_t w0 = c0 == 0 ? 0 : c0 - 1, w1 = std::min(c1 + 2, nz);
    std::size_t have = 0;  // layers [w0, w0 + have) already in the buffer
    if (end_ > w0 && begin_ <= w0) {
      have = end_ - w0;
      std::memmove(buffer_.data(), buffer_.data() + (w0 - begin_) * plane_,
                   have * plane_ * sizeof(double));
    }
    const auto t0 = Clock::now();
    if (w0 + have < w1)
      source_.read_layers(w0 + have, w1 - w0 - have, buffer_.data() + have * plane_);
    seconds += seconds_since(t0);
    begin_ = w0;
    end_ = w1;
    return SampleWindow{buffer_.data(), SampleType::float64, w0 * plane_};
  }
  std::size_t bytes() const { return buffer_.size() * sizeof(double); }

 private:
  LayerSource& source_;
  std::size_t plane_;
  std::vector<double> buffer_;
  std::size_t begin_ = 0, end_ = 0;  // the layers in the buffer
};

bool needs_magnitude(double a, double b) {
  return std::isfinite(a) || std::isfinite(b);
}

// Runs make_functor(grid, window) over every slab of `stream`, handing each piece to the sink.
template <class Mesh, class Sink, class MakeFunctor>
StreamStats stream(LayerSource& source, const VolumeOptions& options, const StreamOptions& stream,
                   Sink& sink, bool skip_cells, const MakeFunctor& make_functor) {
  if (stream.slab_layers == 0) throw std::invalid_argument("slab_layers must be >= 1");
  const Volume grid = grid_of(source);
  const std::size_t layers = grid.dims[2] - 1;
  const std::size_t slabs = slab_count(source.grid(), stream.slab_layers);
  const std::size_t s0 = std::min(stream.first_slab, slabs);
  const std::size_t s1 = std::min(std::max(stream.end_slab, s0), slabs);
  StreamStats st;
  Mesh piece;
  MeshOutput out;
  if constexpr (std::is_same_v<Mesh, TetMesh>)
    out.tets = &piece;
  else
    out.tris = &piece;
  ChunkMerger merger(out);
  SlabSamples samples(source, stream.slab_layers);
  st.sample_buffer_bytes = samples.bytes();
  const double plane_cells = double(grid.dims[0] - 1) * double(grid.dims[1] - 1);
  const double total_cells =
      plane_cells * double(std::min(s1 * stream.slab_layers, layers) - s0 * stream.slab_layers);
  double cells_before = 0;
  std::function<void(double)> progress;
  if (options.progress)
    progress = [&](double f) {
      options.progress((cells_before + f * plane_cells * stream.slab_layers) / total_cells);
    };
  for (std::size_t s = s0; s < s1; ++s) {
    const std::size_t c0 = s * stream.slab_layers;
    const std::size_t c1 = std::min(c0 + stream.slab_layers, layers);
    if (!skip_cells) {
      const SampleWindow window = samples.load(c0, c1, st.seconds_read);
      const auto make = [&] { return make_functor(grid, window); };
      sweep_chunks(grid, LayerRange{c0, c1}, chunk_sweeps(make, grid), merger,
                   Parallel{options.threads, &progress}, st.volume);
    }
    const auto t0 = Clock::now();
    sink.add(piece, merger.piece_start());
    st.seconds_sink += seconds_since(t0);
    st.volume.vertices += piece.points.size();
    if constexpr (std::is_same_v<Mesh, TetMesh>)
      st.volume.tets += piece.tets.size();
    else
      st.volume.triangles += piece.triangles.size();
    ++st.pieces;
    ++st.slabs;
    merger.start_piece();
    if (stream.independent_pieces) merger.forget_planes();
    cells_before += plane_cells * double(c1 - c0);
  }
  if (options.progress && s1 > s0) options.progress(1.0);
  return st;
}

void check_magnitude(const StreamOptions& stream) {
  if (std::isnan(stream.magnitude))
    throw std::invalid_argument("streaming: StreamOptions::magnitude is needed (max_abs_sample)");
}

}  // namespace

std::size_t slab_count(const VolumeGrid& grid, std::size_t slab_layers) {
  if (grid.dims[2] < 2 || slab_layers == 0) return 0;
  return (grid.dims[2] - 1 + slab_layers - 1) / slab_layers;
}

std::size_t slab_layers_for(const VolumeGrid& grid, std::size_t memory_bytes,
                            double bytes_per_cell) {
  const double plane = double(grid.dims[0]) * double(grid.dims[1]);
  const double fixed = 3 * plane * sizeof(double);
  const double per_layer = plane * (sizeof(double) + bytes_per_cell);
  if (double(memory_bytes) < fixed + per_layer) return 0;
  const double h = (double(memory_bytes) - fixed) / per_layer;
  const double layers = grid.dims[2] > 1 ? double(grid.dims[2] - 1) : 1.0;
  return static_cast<std::size_t>(std::min(h, layers));
}

double max_abs_sample(LayerSource& source, std::size_t first_layer, std::size_t end_layer,
                      std::size_t layers_per_read) {
  const std::size_t plane = source.grid().dims[0] * source.grid().dims[1];
  end_layer = std::min(end_layer, source.grid().dims[2]);
  layers_per_read = std::max<std::size_t>(layers_per_read, 1);
  std::vector<double> buffer(std::min(layers_per_read, end_layer) * plane);
  double m = 0;
  for (std::size_t k = first_layer; k < end_layer; k += layers_per_read) {
    const std::size_t n = std::min(layers_per_read, end_layer - k);
    source.read_layers(k, n, buffer.data());
    for (std::size_t s = 0; s < n * plane; ++s) m = std::max(m, std::abs(buffer[s]));
  }
  return m;
}

StreamStats stream_interval_volume(LayerSource& source, double alpha, double beta,
                                   const VolumeOptions& options, const StreamOptions& stream,
                                   TetSink& sink) {
  if (std::isnan(alpha) || std::isnan(beta)) throw std::invalid_argument("alpha or beta is NaN");
  if (alpha > beta) throw std::invalid_argument("alpha > beta");
  if (alpha < beta && needs_magnitude(alpha, beta)) check_magnitude(stream);
  const Scheme scheme = options.scheme;
  const double magnitude = stream.magnitude;
  return volume::stream<TetMesh>(source, options, stream, sink, /*skip_cells=*/!(alpha < beta),
                                 [=](const Volume& grid, SampleWindow window) {
                                   return IntervalCells(grid, scheme, alpha, beta, magnitude,
                                                        window);
                                 });
}

StreamStats stream_decompose_volume(LayerSource& source, double iso, const VolumeOptions& options,
                                    const StreamOptions& stream, TetSink& sink) {
  const Scheme scheme = options.scheme;
  return volume::stream<TetMesh>(source, options, stream, sink, false,
                                 [=](const Volume& grid, SampleWindow window) {
                                   return DecomposeCells(grid, scheme, iso, window);
                                 });
}

StreamStats stream_isosurface(LayerSource& source, double w, const VolumeOptions& options,
                              const StreamOptions& stream, TriSink& sink) {
  if (!std::isfinite(w)) throw std::invalid_argument("the isovalue must be finite");
  check_magnitude(stream);
  const Scheme scheme = options.scheme;
  const double magnitude = stream.magnitude;
  return volume::stream<TriMesh>(source, options, stream, sink, false,
                                 [=](const Volume& grid, SampleWindow window) {
                                   return IsosurfaceCells(grid, scheme, w, magnitude, window);
                                 });
}

}  // namespace tptd::volume
