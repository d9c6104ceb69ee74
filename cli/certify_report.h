#pragma once
// tptd certify's report (cli/certify_command.cpp computes it, this formats it): the thresholds,
// the trilinear and mesh topology, the verdict and the localization, as text or one JSON line
// (keys in docs/certify.md).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tptd/verify/cell_pieces.h"
#include "tptd/verify/global_topology.h"
#include "tptd/verify/mesh_topology.h"

namespace tptd::cli {

// One threshold: the requested text, the exact value certified, the double the mesh is built at.
struct Threshold {
  const char* name = "w";
  std::string text;
  bool infinite = false;  // -inf / inf: the exact value used is one beyond the data range
  int infinite_sign = 0;
  verify::Rational exact;  // what the global topology is asked for
  double built_at = 0;     // the double the in-process mesh is built at
  // The value is no double: the double the mesh is built at is certified.
  bool not_a_double = false;
  bool double_critical = false;  // ... and that double is critical (the value itself is regular)
  // The double the mesh is built at is critical, and the mesh (built here, no --nudge) realizes
  // the side just below it (docs/volumes.md, "Critical values"): result is at regular_below.
  bool side_below = false;
  verify::GlobalTopology result;
};

// One certify report (one per scheme when several are built).
struct Result {
  std::string source, kind;  // "isosurface" / "interval_volume"
  std::array<std::size_t, 3> dims{};
  std::string mesh_source, scheme, mesh_file;
  std::vector<Threshold> thresholds;
  std::string status;  // match, mismatch, critical, undecided
  int exit = 0;
  std::string message;
  verify::Betti trilinear, plus, minus;
  std::optional<verify::MeshTopology> mesh;
  std::vector<std::string> differs;
  std::optional<verify::CellPieces> cells;
  std::uint64_t tptd_fallbacks = 0;
  double t_read = 0, t_trilinear = 0, t_mesh = 0, t_mesh_topology = 0, t_cells = 0;
};

void write_certify_json(const Result& r);
void print_certify_text(const Result& r);

}  // namespace tptd::cli
