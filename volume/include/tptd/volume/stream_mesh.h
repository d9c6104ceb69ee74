#pragma once
// Whole volumes larger than memory: the sweep of volume_mesh.h run slab by slab of z layers, the
// samples read from a LayerSource (core's layer_source.h) as it goes and each slab's mesh handed
// to a TetSink / TriSink (core's mesh_sink.h) as soon as it is done. Peak memory depends on
// nx * ny * slab_layers, not on nz nor on the output's size.
//
// Same output: with shared pieces (the default) the pieces concatenated are, byte for byte, the
// mesh interval_volume / isosurface / decompose_volume make from the same samples, for any slab
// height and thread count. With independent pieces each slab is a mesh of its own (the vertices on
// the plane between two slabs are in both), as the pieces of a .pvtu; slab s is cell layers
// [s * slab_layers, (s + 1) * slab_layers), so the pieces depend on slab_layers only, whoever
// (which thread, which MPI rank) sweeps them.
// Start here: stream_interval_volume; slab_layers_for picks the slab height for a memory budget.
#include <cstddef>
#include <cstdint>
#include <limits>

#include "tptd/layer_source.h"
#include "tptd/mesh_sink.h"
#include "tptd/volume/volume_mesh.h"

namespace tptd::volume {

struct StreamOptions {
  std::size_t slab_layers = 64;     // cell layers per slab, >= 1
  bool independent_pieces = false;  // each slab its own mesh (ids from 0 in every piece)
  // The slabs swept: [first_slab, end_slab) (clipped to the volume); an MPI rank's share.
  std::size_t first_slab = 0, end_slab = std::numeric_limits<std::size_t>::max();
  // max |sample| over the WHOLE volume (max_abs_sample below, reduced over ranks), which the lift
  // off the levels depends on; needed when a level is finite (std::invalid_argument if NaN).
  double magnitude = std::numeric_limits<double>::quiet_NaN();
};

struct StreamStats {
  VolumeStats volume;  // of the slabs swept; vertices: summed over the pieces
  std::size_t slabs = 0, pieces = 0;
  double seconds_read = 0;              // in LayerSource::read_layers
  double seconds_sink = 0;              // in TetSink / TriSink::add (encoding and writing)
  std::size_t sample_buffer_bytes = 0;  // the slab's samples as doubles
};

// The number of slabs of `grid` at `slab_layers` cell layers per slab.
std::size_t slab_count(const VolumeGrid& grid, std::size_t slab_layers);

// The largest slab height whose sample buffer (doubles, with the 3 extra layers a slab needs) and
// estimated output (`bytes_per_cell` per cell) fit in `memory_bytes`; 0 when not even one layer
// fits.
std::size_t slab_layers_for(const VolumeGrid& grid, std::size_t memory_bytes,
                            double bytes_per_cell);

// max |v| over layers [first_layer, end_layer) of `source` (read `layers_per_read` at a time);
// over all layers this is StreamOptions::magnitude. A first pass: the source is then spent.
double max_abs_sample(LayerSource& source, std::size_t first_layer, std::size_t end_layer,
                      std::size_t layers_per_read);

// As interval_volume, decompose_volume and isosurface (volume_mesh.h; same arguments and
// exceptions), streamed. The source is read once, layers in increasing order.
// @param[in,out] source  the samples; its grid as check_volume requires
// @param[in]     stream  the slabs, their height and sharing, the magnitude
// @param[out]    sink    gets one piece per slab swept, in slab order (empty pieces too)
// @return  the counts and times of the slabs swept
StreamStats stream_interval_volume(LayerSource& source, double alpha, double beta,
                                   const VolumeOptions& options, const StreamOptions& stream,
                                   TetSink& sink);
StreamStats stream_decompose_volume(LayerSource& source, double iso, const VolumeOptions& options,
                                    const StreamOptions& stream, TetSink& sink);
StreamStats stream_isosurface(LayerSource& source, double w, const VolumeOptions& options,
                              const StreamOptions& stream, TriSink& sink);

}  // namespace tptd::volume
