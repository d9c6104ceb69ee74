// tptd isosurface: marching tetrahedra at F = W over the chosen decomposition.
#include <cmath>

#include "args.h"
#include "command.h"
#include "tptd/volume/synthetic.h"
#include "volume_run.h"

namespace tptd::cli {
namespace {

const char* kHelp =
    "usage: tptd isosurface (INPUT | --synthetic NAME [--size N] [--seed S]) --iso W\n"
    "                       [--scheme tptd|std|6fold|5fold] [--threads N] [-o OUT.ply|.obj|.pvtu]\n"
    "                       [--stats table|json|none]\n"
    "\n"
    "The isosurface F = W by marching tetrahedra over the cell decomposition (default tptd;\n"
    "std and ctd both mean STD at W). Shared vertices appear once; triangle normals point\n"
    "towards larger F. Inputs as for `tptd intervol --help`. Synthetic volumes default W to\n"
    "their interval's upper (or lower) bound.\n";

// W defaults to a synthetic volume's upper (else lower) bound; a file needs --iso.
void complete(VolumeArgs& a) {
  if (!a.have_iso && !a.synthetic.empty()) {
    const volume::SyntheticInfo* s = volume::find_synthetic(a.synthetic);
    a.iso = std::isfinite(s->beta) ? s->beta : s->alpha;
    a.have_iso = true;
  }
  if (!a.have_iso) throw UsageError("--iso W is required");
}

VolumeMesh extract(const Volume& v, const VolumeArgs& a, const volume::VolumeOptions& o,
                   volume::VolumeStats& s) {
  return volume::isosurface(v, a.iso, o, &s);
}

volume::StreamStats stream(LayerSource& source, const VolumeArgs& a, const volume::VolumeOptions& o,
                           const volume::StreamOptions& s, TetSink* tets, TriSink* tris) {
  (void)tets;
  (void)tris;
  return volume::stream_isosurface(source, a.iso, o, s, *tris);
}

bool needs_magnitude(const VolumeArgs& a) {
  (void)a;
  return true;
}

constexpr AcceptedOptions kOptions{.interval = false, .iso = true};
const VolumeCommand kIsosurface{"isosurface",
                                kHelp,
                                kOptions,
                                MeshKind::triangles,
                                /*show_interval=*/false,
                                complete,
                                extract,
                                stream,
                                needs_magnitude};

int run(const std::vector<std::string>& args) {
  return run_volume_command(kIsosurface, args);
}

}  // namespace

TPTD_COMMAND("isosurface", "isosurface F = W of a volume (marching tets), PLY/OBJ", run);

}  // namespace tptd::cli
