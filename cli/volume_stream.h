#pragma once
// The streamed flow of `tptd intervol`, `isosurface` and `decompose` (volume_run.h decides when):
// the volume read slab by slab (io's open_volume_layers, or a synthetic volume computed layer by
// layer), each slab's mesh written as it is done (io's write_mesh_stream.h: one .vtu piece per
// slab of a .pvtu, or one streamed .msh / .mesh / .ply / .obj file), and, under mpirun, each rank
// sweeping its own share of the slabs with rank 0 writing the .pvtu index and the stats.
#include <memory>

#include "memory_budget.h"
#include "mpi_context.h"
#include "tptd/layer_source.h"
#include "tptd/volume/volume_mesh.h"
#include "volume_common.h"

namespace tptd::cli {

struct VolumeCommand;

// The input's samples, layer by layer (a file by its extension or raw layout, or --synthetic).
std::unique_ptr<LayerSource> open_layers(const VolumeArgs& a);

// Runs `command` streamed per `plan` (plan.stream) on this rank of `group` with `options` (scheme,
// threads, progress); returns the exit status (0) after printing the stats (rank 0). Throws as
// run_volume_command does; a failure on any rank fails every rank, and nothing is left behind.
int run_streamed(const VolumeCommand& command, const VolumeArgs& a, const RunPlan& plan,
                 const ProcessGroup& group, const volume::VolumeOptions& options);

}  // namespace tptd::cli
