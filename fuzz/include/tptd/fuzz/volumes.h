#pragma once
// Whole-volume fuzzing (tptd fuzz --volumes, docs/audit.md "Whole-volume fuzzing"): seeded small
// volumes, 2..8 samples per axis, with sample values from the cell fuzzer's distributions, through
// the extractors (isosurface: TPTD and STD; interval volume: TPTD and CTD) and the exact global
// certificate (verify/: global_topology against mesh_topology). A failure is shrunk to the smallest
// sub-block (fewest samples, then first in x-fastest order) that still fails the same check at the
// same value(s) for the same reason.
//
// Volume `index` of (seed, distribution) depends on nothing else: dims and values come from
// counter-based hashes and fuzz_cell, so --start and a corpus entry reproduce it exactly.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tptd/decomposition.h"
#include "tptd/fuzz/distributions.h"
#include "tptd/verify/topology.h"
#include "tptd/volume.h"

namespace tptd::fuzz {

// One check: a scheme and the exact value(s) it is certified at.
struct VolumeCheck {
  bool interval = false;  // false: isosurface at a; true: interval volume [a, b]
  Scheme scheme = Scheme::tptd;
  double a = 0, b = 0;  // doubles (the meshes are built at them; certified exactly)
};

struct VolumeOutcome {
  enum Kind : unsigned char {
    certified,  // the mesh has the exact trilinear Betti numbers
    failed,     // it does not (or is not a manifold)
    critical,   // a value is critical for this volume: nothing certified
    undecided,  // the oracle could not decide some cell
  } kind = certified;
  verify::Betti trilinear, mesh;
  bool mesh_claimed = false;
  bool non_finite = false;  // the mesh has NaN/Inf coordinates
  std::string why;          // failed: the mesh's reason or the differing Betti numbers
};
const char* to_string(VolumeOutcome::Kind k);

// Builds the mesh of `check` on `volume` and certifies it.
// @param[in] volume  nx, ny, nz >= 2 samples, finite values
// @param[in] check   the scheme and the value(s)
// @return  the verdict, both Betti numbers and the reason of a failure
VolumeOutcome check_volume(const Volume& volume, const VolumeCheck& check);

// The smallest sub-block of `volume` (each axis at least 2 samples) on which `check` still fails
// for the same reason (outcome_reason).
// @param[in]  volume  a volume on which `check` fails
// @param[out] offset  (optional) the block's lowest sample in `volume`
// @return  the block (its origin and spacing those of its samples in `volume`)
Volume shrink_volume(const Volume& volume, const VolumeCheck& check,
                     std::array<std::size_t, 3>* offset = nullptr);

struct FuzzVolume {
  Volume volume;
  std::vector<VolumeCheck> checks;  // in a fixed order: iso TPTD, iso STD, interval TPTD, CTD
  int moved = 0;                    // values replaced by a regular neighbour
};
// Volume `index` of distribution `d` for `seed`; the isovalue is the midpoint of two samples, the
// interval's ends two more such midpoints (a regular value near them where they are critical;
// checks whose values stay critical are left out).
// @return  the volume, its checks, and how many values were moved off critical ones
FuzzVolume fuzz_volume(Dist d, std::uint64_t seed, std::uint64_t index);

struct VolumeFailure {
  Dist dist;
  std::uint64_t index = 0;
  VolumeCheck check;
  VolumeOutcome outcome;
  std::uint64_t seed = 1;
  Volume volume;  // the fuzzed volume
  bool shrunk = false;
  Volume block;  // the smallest failing sub-block (when shrunk)
  std::array<std::size_t, 3> offset{};
  VolumeOutcome block_outcome;
};

// Why a check failed: "non_finite" (NaN/Inf vertices), "not_manifold" (no Betti numbers for the
// merged mesh), "betti" (a manifold with other Betti numbers); "certified", "critical",
// "undecided" for the other outcomes.
std::string outcome_reason(const VolumeOutcome& o);

struct VolumeRunOptions {
  std::vector<Dist> dists = all_distributions();
  std::uint64_t seed = 1;
  long start = 0;     // first global item (item g: volume g / D of distribution dists[g % D])
  long volumes = 60;  // items (-1: no limit)
  double seconds = -1;
  int max_shrink = 5;
  std::string corpus_dir;  // "": nothing written; else every shrunk failure as a .vol file
  std::function<void(const struct VolumeRunSummary&)> progress;  // after every volume
};

struct VolumeRunSummary {
  long volumes = 0, checks = 0, certified = 0, failures = 0;
  long moved = 0;    // values that were critical and replaced by a regular neighbour
  long skipped = 0;  // checks left out: a value stayed critical, or the oracle was undecided
  long samples = 0;  // over all volumes
  std::vector<long> per_dist_volumes, per_dist_failures;  // by options.dists
  // Failures by reason: "non_finite" (NaN/Inf vertices), "not_manifold" (no Betti numbers claimed
  // for the mesh: duplicate points, degenerate or non-manifold elements after exact merging),
  // "betti" (a manifold mesh with other Betti numbers than the trilinear ones).
  long failed_non_finite = 0, failed_not_manifold = 0, failed_betti = 0;
  // Of the failures: interval checks whose interval is narrower than the doubles resolve
  // (volume::interval_narrower_than_doubles_resolve; the volume commands warn there).
  long failed_thin_interval = 0;
  std::vector<VolumeFailure> failures_found;  // the first few (shrunk up to max_shrink)
  std::vector<std::string> corpus_files;      // written (or already there) with corpus_dir
  double seconds = 0;
  int exit_status() const { return failures ? 1 : 0; }
};

// Failures are counted, shrunk (up to max_shrink) and listed, never thrown.
// @param[in] options  volumes >= 0 or seconds >= 0, else the run never ends
// @return  the counts, the first failures, the corpus files written
VolumeRunSummary run_volumes(const VolumeRunOptions& options);

// The corpus of volume failures: one text file per failure (volume-<scheme>-<hash>.vol), one
// item per line: status (open: must fail with the recorded reason; fixed: must certify), the
// finding, where it came from, the check, the block's origin, dims and values (shortest
// round-trip decimals, x fastest; spacing 1), the reason and the Betti numbers. Origin matters:
// vertex coordinates, hence their rounding, depend on it.
struct VolumeCase {
  std::string status = "open", finding;
  std::string from;  // "<dist> seed <s> index <i> dims <nx>x<ny>x<nz>"
  VolumeCheck check;
  Volume volume;
  std::string reason;
};
// The block (or the whole volume when not shrunk) of a failure as a corpus entry.
VolumeCase volume_case(const VolumeFailure& f);
std::string volume_case_text(const VolumeCase& c);
// Throws std::runtime_error("<path>: <problem>") on a malformed file.
VolumeCase read_volume_case(const std::string& path);
// @return  "" when the case behaves as recorded (open: fails with its reason; fixed: certifies),
//          else why not
std::string replay_volume_case(const VolumeCase& c);

}  // namespace tptd::fuzz
