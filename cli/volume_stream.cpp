#include "volume_stream.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "tptd/io/read_volume_layers.h"
#include "tptd/io/write_mesh_stream.h"
#include "tptd/volume/synthetic.h"
#include "volume_run.h"
#include "volume_stats.h"

namespace tptd::cli {
namespace {

// No -o: the pieces are counted (by the sweep's stats) and dropped.
struct DropTets final : TetSink {
  void add(const TetMesh&, std::uint64_t) override {}
};
struct DropTris final : TriSink {
  void add(const TriMesh&, std::uint64_t) override {}
};

// The sink of the output and its commit.
struct Output {
  std::unique_ptr<io::PvtuStream> pvtu;
  std::unique_ptr<io::TetFileStream> tet_file;
  std::unique_ptr<io::TriFileStream> tri_file;
  DropTets drop_tets;
  DropTris drop_tris;

  TetSink* tets() {
    if (pvtu) return pvtu.get();
    if (tet_file) return tet_file.get();
    return &drop_tets;
  }
  TriSink* tris() {
    if (pvtu) return pvtu.get();
    if (tri_file) return tri_file.get();
    return &drop_tris;
  }
  void commit() {
    if (pvtu) pvtu->commit();
    if (tet_file) tet_file->commit();
    if (tri_file) tri_file->commit();
  }
};

void open_output(Output& out, const VolumeArgs& a, MeshKind kind, std::uint64_t first_piece) {
  if (a.output.empty()) return;
  const io::WriteOptions w = write_options(a);
  if (pvtu_output(a))
    out.pvtu = std::make_unique<io::PvtuStream>(a.output, first_piece, w);
  else if (kind == MeshKind::tets)
    out.tet_file =
        std::make_unique<io::TetFileStream>(a.output, io::tet_format_for(a.output, a.msh22), w);
  else
    out.tri_file =
        std::make_unique<io::TriFileStream>(a.output, io::surface_format_for(a.output), w);
}

// The counts of the ranks added up, the times their maxima.
void reduce(const ProcessGroup& group, volume::StreamStats& st, double& seconds_read,
            double& seconds_write) {
  volume::VolumeStats& s = st.volume;
  std::vector<std::uint64_t> n = {
      s.cells,           s.cells_met,      s.std_unmatched, s.pyramid_fixes, s.cells_no_surface,
      s.std_forced_apex, s.tptd_fallbacks, s.tets,          s.triangles,     s.vertices,
      st.slabs,          st.pieces};
  n.insert(n.end(), s.cells_per_case.begin(), s.cells_per_case.end());
  group.sum(n);
  std::size_t i = 0;
  for (std::uint64_t* x :
       {&s.cells, &s.cells_met, &s.std_unmatched, &s.pyramid_fixes, &s.cells_no_surface,
        &s.std_forced_apex, &s.tptd_fallbacks, &s.tets, &s.triangles, &s.vertices})
    *x = n[i++];
  st.slabs = n[i++];
  st.pieces = n[i++];
  for (auto& c : s.cells_per_case) c = n[i++];
  std::vector<double> t = {seconds_read, s.seconds_extract, s.seconds_merge, seconds_write};
  group.max(t);
  seconds_read = t[0];
  s.seconds_extract = t[1];
  s.seconds_merge = t[2];
  seconds_write = t[3];
}

}  // namespace

std::unique_ptr<LayerSource> open_layers(const VolumeArgs& a) {
  if (!a.synthetic.empty()) return volume::synthetic_layers(a.synthetic, a.size, a.seed);
  if (a.raw) return io::open_raw_layers(a.input, raw_options(a));
  return io::open_volume_layers(a.input);
}

int run_streamed(const VolumeCommand& command, const VolumeArgs& a, const RunPlan& plan,
                 const ProcessGroup& group, const volume::VolumeOptions& options) {
  std::unique_ptr<LayerSource> source = open_layers(a);
  const VolumeGrid grid = source->grid();
  volume::StreamOptions so;
  so.slab_layers = plan.slab_layers;
  so.independent_pieces = pvtu_output(a);
  const std::size_t slabs = volume::slab_count(grid, so.slab_layers);
  const auto P = std::size_t(group.size()), r = std::size_t(group.rank());
  so.first_slab = slabs * r / P;
  so.end_slab = slabs * (r + 1) / P;
  Output out;
  volume::StreamStats st;
  double seconds_read = 0, seconds_write = 0, seconds_first_pass = 0;
  // Every rank runs each step, then all agree on whether every rank succeeded before the next
  // collective call: a rank that failed must not leave the others waiting in a reduction.
  const auto on_every_rank = [&](const auto& step) {
    std::string error;
    try {
      step();
    } catch (const std::exception& e) {
      error = e.what();
    }
    if (!group.all(error.empty())) {
      if (!error.empty()) throw std::runtime_error(error);
      throw std::runtime_error("another rank failed (its message is above)");
    }
  };
  if (command.needs_magnitude(a)) {
    std::vector<double> m = {0};
    on_every_rank([&] {
      const double t_pass = seconds_now();
      // A first pass over this rank's layers (a fresh source: the sweep reads from the start).
      const std::size_t k0 = so.first_slab * so.slab_layers;
      const std::size_t k1 = std::min(so.end_slab * so.slab_layers + 1, grid.dims[2]);
      m[0] =
          volume::max_abs_sample(*open_layers(a), k0, k1, std::max<std::size_t>(so.slab_layers, 1));
      seconds_first_pass = seconds_now() - t_pass;
    });
    group.max(m);
    so.magnitude = m[0];
  }
  on_every_rank([&] {
    open_output(out, a, command.output, so.first_slab);
    st = command.stream(*source, a, options, so, out.tets(), out.tris());
  });
  const double t1 = seconds_now();
  on_every_rank([&] { out.commit(); });
  if (group.rank() == 0 && pvtu_output(a))  // after every rank's pieces are in place
    io::write_pvtu_index(
        a.output, slabs,
        command.output == MeshKind::tets ? io::PvtuCells::tets : io::PvtuCells::triangles,
        write_options(a));
  seconds_read = seconds_first_pass + st.seconds_read;  // both passes over the samples
  seconds_write = st.seconds_sink + (seconds_now() - t1);
  reduce(group, st, seconds_read, seconds_write);
  if (group.rank() != 0) return 0;
  std::fputs(fallback_warning(command.name, st.volume).c_str(), stderr);
  if (command.options.interval && std::isfinite(so.magnitude))
    std::fputs(thin_interval_warning(command.name, a, so.magnitude).c_str(), stderr);
  StreamReport stream{true, st.slabs, so.slab_layers, unsigned(group.size())};
  const StatsReport report{command.name, command.show_interval, &a,    grid.dims, &st.volume,
                           seconds_read, seconds_write,         stream};
  std::fputs(format_stats(report).c_str(), stdout);
  return 0;
}

}  // namespace tptd::cli
