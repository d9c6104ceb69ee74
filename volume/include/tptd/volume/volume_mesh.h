#pragma once
// Whole volumes: every cell decomposed by one scheme into one conforming tetrahedral mesh, the
// Nielson-Sung interval volume V(alpha, beta) of that mesh, and marching-tetrahedra isosurfaces.
//
// Conformity: corners are shared by global sample index, face saddles by global face id (computed
// from that face's 4 values only, so both cells get the identical double position and value), body
// saddles belong to one cell, cut points by (the two endpoints' ids, level) and are computed from
// the endpoints in id order. Faces follow the face rule; with STD/CTD a face is split at its saddle
// when either cell's own rule splits it (CTD's pyramid fix, see std_single.h).
//
// Per-cell scheme under CTD for V(alpha, beta): a cell "contains" the isosurface w when some corner
// is < w and some >= w. Both alpha and beta: TPTD; only alpha: STD(alpha); only beta: STD(beta);
// neither: 6-fold. Under STD: STD(alpha) if it contains alpha, else STD(beta), else 6-fold.
// For isosurfaces and decompose, STD and CTD both mean STD(w).
//
// Output order is that of a single-threaded sweep (cells x fastest, then y, then z; vertices in
// order of first use), whatever the thread count: results are identical byte for byte.
//
// Start here for tptd_volume (namespace tptd::volume), the library of whole volumes: a Volume
// (core's volume.h; read by io/ or made by make_synthetic, synthetic.h) goes in, a TetMesh or
// TriMesh (core's mesh.h) in world coordinates comes out, with VolumeStats per case. Main entry
// points: interval_volume (`tptd intervol`), isosurface, decompose_volume. The one-tet clip is
// interval_clip.h. tptd_volume depends on core only.
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>

#include "tptd/decomposition.h"
#include "tptd/mesh.h"
#include "tptd/volume.h"

namespace tptd::volume {

// Case codes in TetMesh::tet_case and in VolumeStats::cells_per_case:
//   0 5-fold or 6-fold cell; 1..5 TPTD case (i)..(v); 11..14 STD case (i)..(iv).
inline constexpr int kCaseCodes = 16;
inline constexpr std::uint8_t kStdCaseBase = 10;

struct VolumeOptions {
  Scheme scheme = Scheme::tptd;  // any; five_fold gives cell (i,j,k) parity (i+j+k) % 2
  unsigned threads = 1;          // 0: std::thread::hardware_concurrency(); at most nz - 1 are used
  // Called from the calling thread with the fraction of cells done, at most every ~0.1 s.
  std::function<void(double)> progress;
};

struct VolumeStats {
  std::uint64_t cells = 0;      // cells in the volume
  std::uint64_t cells_met = 0;  // cells that produced output (met the interval / isosurface)
  std::array<std::uint64_t, kCaseCodes> cells_per_case{};  // among cells_met
  std::uint64_t std_unmatched = 0;  // STD cells where no candidate matched TPTD's sign components
  std::uint64_t pyramid_fixes = 0;  // faces split only because the neighbour splits them (CTD)
  // STD/CTD cells (among cells_met) that hold no boundary isosurface (inside the interval volume):
  // the 6-fold, counted under STD case (i) (code 11) like the paper's Table 3.
  std::uint64_t cells_no_surface = 0;
  // STD/CTD cells (among cells_met) built as pyramids from a forced face's saddle (counted under
  // STD case (i) or (ii) by their number of ambiguous faces).
  std::uint64_t std_forced_apex = 0;
  // Cells where decompose_tptd threw (an impossible saddle count, or a case it could not build):
  // decomposed by decompose_centre_fallback instead (face rule kept, topology not claimed).
  std::uint64_t tptd_fallbacks = 0;
  std::uint64_t tets = 0, triangles = 0, vertices = 0;
  double seconds_extract = 0;  // decomposition + clipping / marching, all threads
  double seconds_merge = 0;    // joining the per-thread pieces
  unsigned threads = 1;        // threads used
};

// Common to the three functions below:
// @param[in]  volume   the samples; check_volume's requirements
// @param[in]  options  the scheme, the thread count and a progress callback
// @param[out] stats    null, or overwritten on success with this run's counts and timings
// @return  points in world coordinates (origin + spacing * grid position) with their values
// @throws std::invalid_argument  from check_volume, or for a bad isovalue or interval (below)
// @throws std::length_error      when the output would need more than 2^32 - 1 vertices

// The decomposition of every cell. `iso` is the isovalue STD/CTD preserve (ignored by the others;
// NaN means none: 6-fold everywhere).
// @param[in] iso  the isovalue, or NaN
// @return  every cell's tets, tet_case[t] the case code of tet t's cell
TetMesh decompose_volume(const Volume& volume, const VolumeOptions& options,
                         double iso = std::numeric_limits<double>::quiet_NaN(),
                         VolumeStats* stats = nullptr);

// V(alpha, beta) = {alpha <= F <= beta}; alpha may be -inf, beta +inf. Throws
// std::invalid_argument if alpha > beta or either is NaN. Points on the boundary surfaces have
// point value exactly alpha or beta. alpha == beta gives an empty mesh and all-zero stats.
// @param[in] alpha, beta  the interval, alpha <= beta
// @return  the tets of V(alpha, beta), tet_case[t] the case code of tet t's cell
TetMesh interval_volume(const Volume& volume, double alpha, double beta,
                        const VolumeOptions& options, VolumeStats* stats = nullptr);

// max |v| over the samples (0 for none): the data's magnitude m that the lift off the levels
// (docs/volumes.md, "Critical values") scales its windows by.
double max_abs_sample(const Volume& volume);

// True when the interval is narrower than the lift can keep apart in double coordinates:
// beta - alpha < 2^-40 max(m, |alpha|, |beta|) (both finite). The levels' cut points on an edge
// then lie within rounding of each other or of a vertex, and the written mesh may have merged
// points and flat tets although its combinatorics are right (docs/audit.md, "Whole-volume
// fuzzing"); the volume commands warn.
// @param[in] magnitude    max_abs_sample of the volume
// @param[in] alpha, beta  the interval
bool interval_narrower_than_doubles_resolve(double magnitude, double alpha, double beta);

// Marching tetrahedra at w over the decomposition (sign: F >= w is inside). Triangles are oriented
// with their normal towards larger F; shared vertices appear once.
// @param[in] w  the isovalue; std::invalid_argument unless finite
TriMesh isosurface(const Volume& volume, double w, const VolumeOptions& options,
                   VolumeStats* stats = nullptr);

// "tptd i" ... "std iv", "5/6fold" (code 0) for a case code; "" for unused codes.
// @param[in] code  a value of TetMesh::tet_case or an index into VolumeStats::cells_per_case
std::string case_code_name(int code);

// Throws std::invalid_argument when the volume has fewer than 2 samples along an axis, more than
// 2^40 samples, values.size() != nx*ny*nz, a spacing not finite and > 0, an origin not finite, or
// a NaN/Inf value. The three functions above call it.
// @param[in] volume  the volume to check
void check_volume(const Volume& volume);

// check_volume's checks of the grid alone (dims, size, spacing, origin); volume.values is not
// looked at (the streaming sweep reads the samples later).
void check_grid(const Volume& volume);

}  // namespace tptd::volume
