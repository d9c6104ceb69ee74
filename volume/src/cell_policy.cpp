#include "cell_policy.h"

#include <exception>

#include "tptd/cube.h"
#include "tptd/five_fold.h"
#include "tptd/six_fold.h"
#include "tptd/std_single.h"
#include "tptd/tptd.h"

namespace tptd::volume {
namespace {

// The cell meets the isosurface w: some corner is < w and some >= w.
bool contains(double min, double max, double w) {
  return min < w && w <= max;
}

}  // namespace

CellPolicy::Mode CellPolicy::mode(double min, double max) const {
  const bool a = contains(min, max, levels_.first), b = contains(min, max, levels_.second);
  if (scheme_ == Scheme::ctd && a && b) return {Mode::tptd, NAN};
  if (a) return {Mode::std_at_w, levels_.first};
  if (b) return {Mode::std_at_w, levels_.second};
  return {};
}

void CellPolicy::decompose(const GridCell& cell, CellDecomposition& out, VolumeStats& stats) const {
  const Cell& c = cell.cell;
  out.code = 0;
  out.centre_vertex = -1;
  out.forced_faces = 0;
  out.no_surface = false;
  out.forced_apex = false;
  switch (scheme_) {
    case Scheme::five_fold: {
      const std::size_t parity = (cell.index[0] + cell.index[1] + cell.index[2]) % 2;
      decompose_five_fold(c, int(parity), out.d);
      break;
    }
    case Scheme::six_fold:
      decompose_six_fold(c, out.d);
      break;
    case Scheme::tptd:
      // Most cells have no saddle (case i: the 6-fold); they skip the saddles' arithmetic. Their
      // out.saddles is left as it was: nothing reads the saddles of a decomposition without them.
      if (cell_has_no_saddles(c)) {
        decompose_six_fold(c, out.d);
        out.code = static_cast<std::uint8_t>(TptdCase::i);
        break;
      }
      cell_saddles(c, out.saddles);
      decompose_tptd_cell(c, out, stats);
      break;
    case Scheme::std_single:
    case Scheme::ctd:
      decompose_stratified(cell, out, stats);
      break;
  }
}

void CellPolicy::decompose_stratified(const GridCell& cell, CellDecomposition& out,
                                      VolumeStats& stats) const {
  const Cell& c = cell.cell;
  cell_saddles(c, out.saddles);
  const Mode m = mode(cell.min, cell.max);
  if (m.kind == Mode::tptd) {
    decompose_tptd_cell(c, out, stats);
    return;
  }
  std::array<bool, 6> force{};
  const bool any = forced_faces(cell, out.saddles, m, force);
  out.no_surface = m.kind != Mode::std_at_w;
  const StdResult r = decompose_std(c, out.saddles, m.w, out.d, any ? &force : nullptr);
  if (r.apex_body == 2) out.centre_vertex = int(out.d.vertices.size()) - 1;  // the centre apex
  out.forced_apex = r.apex_face >= 0 && force[r.apex_face];
  out.code = static_cast<std::uint8_t>(kStdCaseBase + static_cast<int>(r.std_case));
  if (!r.matched) ++stats.std_unmatched;
  for (int f = 0; f < 6; ++f) out.forced_faces += force[f];
}

// A face with its saddle inside is split by a neighbour under TPTD always, under STD at w when it
// is ambiguous at w; when the neighbour splits it and this cell's own rule does not, it is forced.
bool CellPolicy::forced_faces(const GridCell& cell, const CellSaddles& saddles, const Mode& mine,
                              std::array<bool, 6>& force) const {
  const Cell& c = cell.cell;
  bool any = false;
  for (int f = 0; f < 6; ++f) {
    if (!saddles.face[f].inside()) continue;
    const int axis = face_axis(f), side = face_side(f);
    std::size_t n[3] = {cell.index[0], cell.index[1], cell.index[2]};
    if (side == 0 && n[axis] == 0) continue;
    if (side == 1 && n[axis] + 2 >= cells_.volume().dims[axis]) continue;
    n[axis] = side == 0 ? n[axis] - 1 : n[axis] + 1;
    double nmin, nmax;
    cells_.range(n[0], n[1], n[2], nmin, nmax);
    const Mode theirs_mode = mode(nmin, nmax);
    const bool theirs =
        theirs_mode.kind == Mode::tptd ||
        (theirs_mode.kind == Mode::std_at_w && face_ambiguous(c, saddles, f, theirs_mode.w));
    const bool own = mine.kind == Mode::std_at_w && face_ambiguous(c, saddles, f, mine.w);
    if (theirs && !own) {
      force[f] = true;
      any = true;
    }
  }
  return any;
}

// TPTD; where it throws (a case the core cannot yet build), the centre fallback, counted.
void CellPolicy::decompose_tptd_cell(const Cell& c, CellDecomposition& out,
                                     VolumeStats& stats) const {
  const CellSaddles& s = out.saddles;
  if (s.face_count == 0 && s.body.count == 0) {  // case (i) is the 6-fold
    decompose_six_fold(c, out.d);
    out.code = static_cast<std::uint8_t>(TptdCase::i);
    return;
  }
  try {
    decompose_tptd(c, s, out.d);
    out.code = static_cast<std::uint8_t>(out.d.decisions.tptd_case);
  } catch (const std::exception&) {
    decompose_centre_fallback(c, s, out.d);
    out.centre_vertex = int(out.d.vertices.size()) - 1;  // the Steiner point is the last vertex
    ++stats.tptd_fallbacks;
    out.code = static_cast<std::uint8_t>(classify_tptd(s.face_count, s.body.count));
  }
}

void CellPolicy::count_met(const CellDecomposition& cell, VolumeStats& stats) const {
  ++stats.cells_met;
  ++stats.cells_per_case[cell.code];
  if (!stratified()) return;
  stats.pyramid_fixes += cell.forced_faces;
  stats.cells_no_surface += cell.no_surface;
  stats.std_forced_apex += cell.forced_apex;
}

}  // namespace tptd::volume
