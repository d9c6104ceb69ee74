// Whole-volume fuzzing (volumes.h): seeded small volumes through the extractors and the exact
// global certificate, failures shrunk to the smallest failing sub-block.
#include "tptd/fuzz/volumes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <tuple>

#include "tptd/text/number.h"
#include "tptd/verify/global_topology.h"
#include "tptd/verify/mesh_topology.h"
#include "tptd/volume/volume_mesh.h"

namespace tptd::fuzz {
namespace {

constexpr std::uint64_t kVolumeSalt = 0x766f6c756d657321ull;  // keeps volumes apart from cells

std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

verify::Rational exact(double v) { return verify::rational_from_double(v); }

// A regular double at or next to `w` for this volume: w itself, else the nearest regular
// rational above it (or the double nearest to that, when regular). `moved` counts replacements.
std::optional<double> regular_double(const Volume& v, double w, int& moved) {
  verify::GlobalOptions o;
  o.nudge = verify::Nudge::up;
  const verify::GlobalTopology g = verify::global_topology(v, exact(w), o);
  if (g.status != verify::GlobalStatus::certified) return std::nullopt;
  if (!g.nudged) return w;
  const double d = verify::rational_approx(g.isovalue);
  if (verify::compare_rationals(exact(d), g.isovalue) != 0) {
    if (verify::global_topology(v, exact(d)).status != verify::GlobalStatus::certified)
      return std::nullopt;
  }
  ++moved;
  return d;
}

double midpoint(double x, double y) { return x / 2 + y / 2; }

}  // namespace

const char* to_string(VolumeOutcome::Kind k) {
  switch (k) {
    case VolumeOutcome::certified:
      return "certified";
    case VolumeOutcome::failed:
      return "failed";
    case VolumeOutcome::critical:
      return "critical";
    case VolumeOutcome::undecided:
      return "undecided";
  }
  return "?";
}

VolumeOutcome check_volume(const Volume& volume, const VolumeCheck& check) {
  VolumeOutcome out;
  verify::MeshTopology m;
  if (!check.interval) {
    const verify::GlobalTopology g = verify::global_topology(volume, exact(check.a));
    if (g.status == verify::GlobalStatus::critical) return out.kind = VolumeOutcome::critical, out;
    if (g.status != verify::GlobalStatus::certified)
      return out.kind = VolumeOutcome::undecided, out;
    out.trilinear = g.surface;
    volume::VolumeOptions o;
    o.scheme = check.scheme;
    m = verify::mesh_topology(volume::isosurface(volume, check.a, o));
  } else {
    const verify::GlobalIntervalTopology g =
        verify::global_interval_topology(volume, exact(check.a), exact(check.b));
    if (g.status == verify::GlobalStatus::critical) return out.kind = VolumeOutcome::critical, out;
    if (g.status != verify::GlobalStatus::certified)
      return out.kind = VolumeOutcome::undecided, out;
    out.trilinear = g.interval;
    volume::VolumeOptions o;
    o.scheme = check.scheme;
    m = verify::mesh_topology(volume::interval_volume(volume, check.a, check.b, o));
  }
  out.mesh_claimed = m.betti_claimed;
  out.non_finite = m.non_finite_points > 0;
  out.mesh = m.betti;
  if (!m.betti_claimed) {
    out.kind = VolumeOutcome::failed;
    out.why = m.why_not;
  } else if (!(m.betti == out.trilinear)) {
    out.kind = VolumeOutcome::failed;
    out.why = "Betti numbers differ";
  }
  return out;
}

Volume shrink_volume(const Volume& volume, const VolumeCheck& check,
                     std::array<std::size_t, 3>* offset) {
  // Every sub-block with at least 2 samples per axis, fewest samples first.
  struct Block {
    std::size_t samples;
    std::array<std::size_t, 3> lo, hi;  // inclusive
  };
  std::vector<Block> blocks;
  const auto& n = volume.dims;
  for (std::size_t k0 = 0; k0 + 1 < n[2]; ++k0)
    for (std::size_t k1 = k0 + 1; k1 < n[2]; ++k1)
      for (std::size_t j0 = 0; j0 + 1 < n[1]; ++j0)
        for (std::size_t j1 = j0 + 1; j1 < n[1]; ++j1)
          for (std::size_t i0 = 0; i0 + 1 < n[0]; ++i0)
            for (std::size_t i1 = i0 + 1; i1 < n[0]; ++i1)
              blocks.push_back(
                  {(i1 - i0 + 1) * (j1 - j0 + 1) * (k1 - k0 + 1), {i0, j0, k0}, {i1, j1, k1}});
  std::stable_sort(blocks.begin(), blocks.end(),
                   [](const Block& a, const Block& b) { return a.samples < b.samples; });
  for (const Block& b : blocks) {
    Volume sub;
    sub.spacing = volume.spacing;
    for (int a = 0; a < 3; ++a) {
      sub.dims[a] = b.hi[a] - b.lo[a] + 1;
      sub.origin[a] = volume.origin[a] + volume.spacing[a] * double(b.lo[a]);
    }
    for (std::size_t k = b.lo[2]; k <= b.hi[2]; ++k)
      for (std::size_t j = b.lo[1]; j <= b.hi[1]; ++j)
        for (std::size_t i = b.lo[0]; i <= b.hi[0]; ++i) sub.values.push_back(volume.at(i, j, k));
    if (check_volume(sub, check).kind == VolumeOutcome::failed) {
      if (offset) *offset = b.lo;
      return sub;
    }
  }
  if (offset) *offset = {0, 0, 0};
  return volume;
}

FuzzVolume fuzz_volume(Dist d, std::uint64_t seed, std::uint64_t index) {
  FuzzVolume f;
  const std::uint64_t key = cell_key(d, seed, index, kVolumeSalt);
  std::uint64_t draw = 0;
  auto next = [&] { return mix(key ^ (0xd1b54a32d192ed03ull * ++draw)); };
  Volume& v = f.volume;
  for (int a = 0; a < 3; ++a) v.dims[std::size_t(a)] = 2 + std::size_t(next() % 7);
  const std::size_t n = v.dims[0] * v.dims[1] * v.dims[2];
  for (std::size_t c = 0; v.values.size() < n; ++c) {
    const FuzzCell cell = fuzz_cell(d, seed ^ kVolumeSalt, index * 64 + c);
    for (double x : cell.cell.values)
      if (v.values.size() < n) v.values.push_back(x);
  }
  auto pick = [&] {
    const double x = v.values[next() % n], y = v.values[next() % n];
    return midpoint(x, y);
  };
  const double w = pick();
  if (const auto r = regular_double(v, w, f.moved)) {
    f.checks.push_back({false, Scheme::tptd, *r, 0});
    f.checks.push_back({false, Scheme::std_single, *r, 0});
  }
  double a = pick(), b = pick();
  if (a > b) std::swap(a, b);
  const auto ra = regular_double(v, a, f.moved), rb = regular_double(v, b, f.moved);
  if (ra && rb && *ra < *rb) {
    f.checks.push_back({true, Scheme::tptd, *ra, *rb});
    f.checks.push_back({true, Scheme::ctd, *ra, *rb});
  }
  return f;
}

VolumeRunSummary run_volumes(const VolumeRunOptions& o) {
  VolumeRunSummary s;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const std::size_t D = o.dists.size();
  s.per_dist_volumes.assign(D, 0);
  s.per_dist_failures.assign(D, 0);
  int shrunk = 0;
  for (long g = o.start; D > 0 && (o.volumes < 0 || g < o.start + o.volumes); ++g) {
    if (o.seconds >= 0 && elapsed() > o.seconds) break;
    const std::size_t di = std::size_t(g) % D;
    const std::uint64_t index = std::uint64_t(g) / D;
    const FuzzVolume fv = fuzz_volume(o.dists[di], o.seed, index);
    ++s.volumes;
    ++s.per_dist_volumes[di];
    s.samples += long(fv.volume.values.size());
    s.moved += fv.moved;
    s.skipped += long(4 - fv.checks.size());
    for (const VolumeCheck& c : fv.checks) {
      const VolumeOutcome out = check_volume(fv.volume, c);
      if (out.kind == VolumeOutcome::critical || out.kind == VolumeOutcome::undecided) {
        ++s.skipped;
        continue;
      }
      ++s.checks;
      if (out.kind == VolumeOutcome::certified) {
        ++s.certified;
        continue;
      }
      ++s.failures;
      ++s.per_dist_failures[di];
      if (out.non_finite)
        ++s.failed_non_finite;
      else if (!out.mesh_claimed)
        ++s.failed_not_manifold;
      else
        ++s.failed_betti;
      if (s.failures_found.size() >= 20) continue;
      VolumeFailure f;
      f.dist = o.dists[di];
      f.index = index;
      f.check = c;
      f.outcome = out;
      f.dims = fv.volume.dims;
      if (shrunk < o.max_shrink) {
        ++shrunk;
        f.block = shrink_volume(fv.volume, c, &f.offset);
        f.block_outcome = check_volume(f.block, c);
        f.shrunk = true;
      }
      s.failures_found.push_back(f);
    }
    if (o.progress) o.progress(s);
  }
  s.seconds = elapsed();
  return s;
}

std::string volume_case_text(const VolumeFailure& f) {
  const Volume& v = f.shrunk ? f.block : Volume{};
  const VolumeOutcome& out = f.shrunk ? f.block_outcome : f.outcome;
  std::string t = "dist " + std::string(to_string(f.dist)) + " index " + std::to_string(f.index) +
                  "\ncheck " + (f.check.interval ? "interval_volume " : "isosurface ") +
                  std::string(to_string(f.check.scheme)) + " " + text::format_double(f.check.a);
  if (f.check.interval) t += " " + text::format_double(f.check.b);
  t += "\nvolume " + std::to_string(f.dims[0]) + "x" + std::to_string(f.dims[1]) + "x" +
       std::to_string(f.dims[2]) + "\n";
  if (f.shrunk) {
    t += "block offset " + std::to_string(f.offset[0]) + " " + std::to_string(f.offset[1]) + " " +
         std::to_string(f.offset[2]) + " dims " + std::to_string(v.dims[0]) + " " +
         std::to_string(v.dims[1]) + " " + std::to_string(v.dims[2]) + "\nvalues";
    for (double x : v.values) t += " " + text::format_double(x);
    t += "\n";
  }
  auto betti = [](const verify::Betti& b) {
    return "(" + std::to_string(b.b0) + ", " + std::to_string(b.b1) + ", " + std::to_string(b.b2) +
           ")";
  };
  t += std::string("outcome ") + to_string(out.kind) + ": trilinear " + betti(out.trilinear) +
       ", mesh " + (out.mesh_claimed ? betti(out.mesh) : "not claimed") +
       (out.why.empty() ? "" : " (" + out.why + ")") + "\n";
  return t;
}

}  // namespace tptd::fuzz
