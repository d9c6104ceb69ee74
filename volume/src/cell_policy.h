#pragma once
// The per-cell policy: which scheme decomposes a cell of the volume (the rules in volume_mesh.h:
// TPTD, STD at one isovalue or the 6-fold under STD/CTD), which of its faces STD must split because
// the neighbouring cell splits them (CTD's pyramid fix), and the TPTD centre fallback. Shared by
// every algorithm (decompose, interval volume, isosurface).
#include <array>
#include <cmath>
#include <cstdint>

#include "grid_cell.h"
#include "tptd/decomposition.h"
#include "tptd/saddles.h"
#include "tptd/volume.h"
#include "tptd/volume/volume_mesh.h"

namespace tptd::volume {

// The isovalues STD and CTD keep: (w, NaN) for decompose and isosurfaces, (alpha, beta) for an
// interval volume. A NaN or infinite level is never in a cell.
struct PolicyLevels {
  double first = NAN, second = NAN;
};

// One cell's decomposition and what the policy decided for it (scratch, reused cell to cell).
struct CellDecomposition {
  Decomposition d;
  CellSaddles saddles;       // computed for TPTD, STD and CTD only
  std::uint8_t code = 0;     // the case code (volume_mesh.h)
  int centre_vertex = -1;    // index in d.vertices of a Steiner point at the cell centre, or -1
  int forced_faces = 0;      // faces split only because the neighbour splits them
  bool no_surface = false;   // STD/CTD cell holding no isosurface it keeps (6-fold, code 11)
  bool forced_apex = false;  // STD cell built as pyramids from a forced face's saddle
};

class CellPolicy {
 public:
  // The samples of `volume`, or of `window` (grid_cell.h); the window must hold the layers of the
  // neighbour cells below and above too (the forced faces look at them).
  CellPolicy(const Volume& volume, Scheme scheme, PolicyLevels levels, SampleWindow window = {})
      : cells_(volume, window), scheme_(scheme), levels_(levels) {}

  // Decomposes `cell` into `out`; counts STD cells with no matching candidate and TPTD fallbacks
  // in `stats` (std_unmatched, tptd_fallbacks).
  void decompose(const GridCell& cell, CellDecomposition& out, VolumeStats& stats) const;

  // Counts a cell that produced output: cells_met, cells_per_case and, under STD/CTD, the pyramid
  // fixes, the cells without a surface and the forced apexes.
  void count_met(const CellDecomposition& cell, VolumeStats& stats) const;

 private:
  // Under STD/CTD: TPTD, STD at level w, or neither (the 6-fold).
  struct Mode {
    enum Kind : char { tptd, std_at_w, neither } kind = neither;
    double w = NAN;
  };
  Mode mode(double min, double max) const;
  bool stratified() const { return scheme_ == Scheme::std_single || scheme_ == Scheme::ctd; }
  void decompose_stratified(const GridCell& cell, CellDecomposition& out, VolumeStats& stats) const;
  // The faces of `cell` to split for its neighbours; returns whether there are any.
  bool forced_faces(const GridCell& cell, const CellSaddles& saddles, const Mode& mine,
                    std::array<bool, 6>& force) const;
  void decompose_tptd_cell(const Cell& cell, CellDecomposition& out, VolumeStats& stats) const;

  GridCells cells_;
  Scheme scheme_;
  PolicyLevels levels_;
};

}  // namespace tptd::volume
