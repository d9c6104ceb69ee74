#pragma once
// Shared by `tptd intervol`, `tptd isosurface` and `tptd decompose`: the input volume (a file or a
// built-in --synthetic one), the scheme, threads, output, progress bar and the stats report.
#include <limits>
#include <string>
#include <vector>

#include "tptd/decomposition.h"
#include "tptd/volume.h"
#include "tptd/volume/volume_mesh.h"

namespace tptd::cli {

enum class StatsFormat { table, json, none };

struct VolumeArgs {
  std::string input;      // a file, or empty with --synthetic
  std::string synthetic;  // built-in volume name
  std::size_t size = 0;   // --size for synthetic volumes (0: its default)
  std::uint64_t seed = 1;
  // raw input
  bool raw = false;
  std::string raw_dims, raw_type = "uint8", raw_spacing;
  bool big_endian = false;
  std::size_t header_bytes = 0;

  Scheme scheme = Scheme::tptd;
  unsigned threads = 0;  // 0: all cores
  std::string output;
  bool msh22 = false;
  bool compress = false;  // --compress: zlib-compressed .vtu
  StatsFormat stats = StatsFormat::table;
  double alpha = -std::numeric_limits<double>::infinity();
  double beta = std::numeric_limits<double>::infinity();
  bool have_alpha = false, have_beta = false;
  double iso = 0;
  bool have_iso = false;
};

// Parses the common flags; `extra` handles command-specific ones (returns true if it used
// args[i], advancing i past any values). Throws UsageError.
VolumeArgs parse_volume_args(const std::vector<std::string>& args, const char* command);

// -inf, inf, +inf or a finite number.
double parse_bound(const std::string& text, const char* what);

Volume load_volume(const VolumeArgs& a, double& seconds);

// A progress bar on stderr when it is a terminal and the run lasts over a second.
class Progress {
 public:
  explicit Progress(const char* label);
  ~Progress();
  void operator()(double fraction);
  void finish();

 private:
  const char* label_;
  double start_;
  bool tty_, shown_ = false;
};

void check_tet_output(const VolumeArgs& a);  // format known, before any work
void check_tri_output(const VolumeArgs& a);
double write_tets(const VolumeArgs& a, const TetMesh& m);  // returns seconds
double write_tris(const VolumeArgs& a, const TriMesh& m);

void print_stats(const char* command, const VolumeArgs& a, const Volume& v, const volume::VolumeStats& s,
                 double seconds_read, double seconds_write);

}  // namespace tptd::cli
