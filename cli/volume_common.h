#pragma once
// The arguments, input and output of `tptd intervol`, `tptd isosurface` and `tptd decompose`: the
// volume (a file or a built-in --synthetic one), the scheme, threads and the output file. The flow
// that uses them is volume_run.h.
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "tptd/decomposition.h"
#include "tptd/io/read_volume.h"
#include "tptd/io/write_mesh.h"
#include "tptd/mesh.h"
#include "tptd/volume.h"

namespace tptd::cli {

enum class StatsFormat { table, json, none };

// What a command writes: tets (.vtu, .msh, .mesh) or triangles (.ply, .obj).
enum class MeshKind { tets, triangles };

// Which of the command-specific options a command accepts.
struct AcceptedOptions {
  bool interval = false;  // --alpha A, --beta B
  bool iso = false;       // --iso W
  bool compress = false;  // --compress (a zlib-compressed .vtu)
};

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
  bool fsync = true;      // false: --no-fsync
  StatsFormat stats = StatsFormat::table;
  double alpha = -std::numeric_limits<double>::infinity();
  double beta = std::numeric_limits<double>::infinity();
  bool have_alpha = false, have_beta = false;
  double iso = 0;
  bool have_iso = false;
  std::size_t memory = 0;       // --memory (bytes; 0: default_memory_limit())
  std::size_t slab_layers = 0;  // --slab-layers (0: from the memory limit)
};

// The writer's options of `a`: --threads, --compress, --no-fsync.
io::WriteOptions write_options(const VolumeArgs& a);

// Parses the common flags and those of `accepted`; `command` names the command in the message
// about an unknown option. Throws UsageError.
VolumeArgs parse_volume_args(const std::vector<std::string>& args, std::string_view command,
                             AcceptedOptions accepted);

// -inf, inf, +inf or a finite number.
double parse_bound(const std::string& text, const char* what);

// The raw layout of --dims, --type, --big-endian, --header-bytes, --spacing. Throws UsageError.
io::RawOptions raw_options(const VolumeArgs& a);

// -o ends in .pvtu (case-insensitive): a partitioned VTK output, always streamed.
bool pvtu_output(const VolumeArgs& a);

// Reads or synthesizes the volume and checks it (throws on a bad file or sample); `seconds` gets
// the time taken.
Volume load_volume(const VolumeArgs& a, double& seconds);

// Before any work: the output's format is known for `kind` and its directory is writable
// (throws io::OutputError otherwise). Nothing to check without -o.
void check_output(const VolumeArgs& a, MeshKind kind);

// Writes the mesh to a.output (nothing without -o); returns the seconds taken.
double write_mesh(const VolumeArgs& a, const TetMesh& m);
double write_mesh(const VolumeArgs& a, const TriMesh& m);

// Seconds on a steady clock, for the stats' timings.
double seconds_now();

}  // namespace tptd::cli
