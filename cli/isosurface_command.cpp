// tptd isosurface: marching tetrahedra at F = W over the chosen decomposition.
#include <cmath>
#include <cstdio>

#include "args.h"
#include "command.h"
#include "tptd/volume/synthetic.h"
#include "volume_common.h"

namespace tptd::cli {
namespace {

const char* kHelp =
    "usage: tptd isosurface (INPUT | --synthetic NAME [--size N] [--seed S]) --iso W\n"
    "                       [--scheme tptd|std|6fold|5fold] [--threads N] [-o OUT.ply|.obj]\n"
    "                       [--stats table|json|none]\n"
    "\n"
    "The isosurface F = W by marching tetrahedra over the cell decomposition (default tptd;\n"
    "std and ctd both mean STD at W). Shared vertices appear once; triangle normals point\n"
    "towards larger F. Inputs as for `tptd intervol --help`. Synthetic volumes default W to\n"
    "their interval's upper (or lower) bound.\n";

int run_isosurface(const std::vector<std::string>& args) {
  for (const auto& a : args)
    if (is_help(a)) {
      std::fputs(kHelp, stdout);
      return 0;
    }
  VolumeArgs a = parse_volume_args(args, "isosurface");
  if (!a.have_iso && !a.synthetic.empty()) {
    const volume::SyntheticInfo* s = volume::find_synthetic(a.synthetic);
    a.iso = std::isfinite(s->beta) ? s->beta : s->alpha;
    a.have_iso = true;
  }
  if (!a.have_iso) throw UsageError("--iso W is required");
  check_tri_output(a);
  double t_read = 0;
  const Volume v = load_volume(a, t_read);
  volume::VolumeOptions o;
  o.scheme = a.scheme;
  o.threads = a.threads;
  Progress bar("isosurface");
  o.progress = [&](double f) { bar(f); };
  volume::VolumeStats s;
  const TriMesh m = volume::isosurface(v, a.iso, o, &s);
  bar.finish();
  const double t_write = write_tris(a, m);
  print_stats("isosurface", a, v, s, t_read, t_write);
  return 0;
}

}  // namespace

TPTD_COMMAND("isosurface", "isosurface F = W of a volume (marching tets), PLY/OBJ",
             run_isosurface);

}  // namespace tptd::cli
