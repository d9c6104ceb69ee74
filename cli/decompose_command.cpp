// tptd decompose: every cell of a volume decomposed into one conforming tetrahedral mesh.
#include <cmath>
#include <cstdio>

#include "args.h"
#include "command.h"
#include "volume_common.h"

namespace tptd::cli {
namespace {

const char* kHelp =
    "usage: tptd decompose (INPUT | --synthetic NAME [--size N] [--seed S])\n"
    "                      [--scheme tptd|6fold|5fold|std|ctd] [--iso W] [--threads N]\n"
    "                      [-o OUT.vtu|.msh|.mesh] [--msh22] [--stats table|json|none]\n"
    "\n"
    "The whole volume as one conforming tetrahedral mesh (default tptd). std and ctd keep the\n"
    "topology of one isovalue and need --iso W. Inputs as for `tptd intervol --help`.\n";

int run_decompose(const std::vector<std::string>& args) {
  for (const auto& a : args)
    if (is_help(a)) {
      std::fputs(kHelp, stdout);
      return 0;
    }
  VolumeArgs a = parse_volume_args(args, "decompose");
  if ((a.scheme == Scheme::std_single || a.scheme == Scheme::ctd) && !a.have_iso)
    throw UsageError("--scheme std/ctd needs --iso W");
  check_tet_output(a);
  double t_read = 0;
  const Volume v = load_volume(a, t_read);
  volume::VolumeOptions o;
  o.scheme = a.scheme;
  o.threads = a.threads;
  Progress bar("decompose");
  o.progress = [&](double f) { bar(f); };
  volume::VolumeStats s;
  const TetMesh m = volume::decompose_volume(v, o, a.have_iso ? a.iso : NAN, &s);
  bar.finish();
  const double t_write = write_tets(a, m);
  print_stats("decompose", a, v, s, t_read, t_write);
  return 0;
}

}  // namespace

TPTD_COMMAND("decompose", "decompose every cell of a volume into one tet mesh", run_decompose);

}  // namespace tptd::cli
