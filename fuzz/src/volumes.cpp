// Whole-volume fuzzing (volumes.h): seeded small volumes through the extractors and the exact
// global certificate, failures shrunk to the smallest failing sub-block.
#include "tptd/fuzz/volumes.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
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

verify::Rational exact(double v) {
  return verify::rational_from_double(v);
}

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

double midpoint(double x, double y) {
  return x / 2 + y / 2;
}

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
  const std::string reason = outcome_reason(check_volume(volume, check));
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
    if (outcome_reason(check_volume(sub, check)) == reason) {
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

// Writes `c` into dir as volume-<scheme>-<hash>.vol (unless that file exists); returns the path.
std::string write_case(const std::string& dir, const VolumeCase& c);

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
      if (c.interval && volume::interval_narrower_than_doubles_resolve(
                            volume::max_abs_sample(fv.volume), c.a, c.b))
        ++s.failed_thin_interval;
      if (s.failures_found.size() >= 20) continue;
      VolumeFailure f;
      f.dist = o.dists[di];
      f.index = index;
      f.check = c;
      f.outcome = out;
      f.seed = o.seed;
      f.volume = fv.volume;
      if (shrunk < o.max_shrink) {
        ++shrunk;
        f.block = shrink_volume(fv.volume, c, &f.offset);
        f.block_outcome = check_volume(f.block, c);
        f.shrunk = true;
        if (!o.corpus_dir.empty())
          s.corpus_files.push_back(write_case(o.corpus_dir, volume_case(f)));
      }
      s.failures_found.push_back(f);
    }
    if (o.progress) o.progress(s);
  }
  s.seconds = elapsed();
  return s;
}

std::string outcome_reason(const VolumeOutcome& o) {
  if (o.kind != VolumeOutcome::failed) return to_string(o.kind);
  return o.non_finite ? "non_finite" : !o.mesh_claimed ? "not_manifold" : "betti";
}

VolumeCase volume_case(const VolumeFailure& f) {
  VolumeCase c;
  const Volume& v = f.shrunk ? f.block : f.volume;
  c.from = std::string(to_string(f.dist)) + " seed " + std::to_string(f.seed) + " index " +
           std::to_string(f.index) + " dims " + std::to_string(f.volume.dims[0]) + "x" +
           std::to_string(f.volume.dims[1]) + "x" + std::to_string(f.volume.dims[2]);
  c.check = f.check;
  c.volume = v;
  c.reason = outcome_reason(f.shrunk ? f.block_outcome : f.outcome);
  return c;
}

namespace {

std::string betti_text(const verify::Betti& b) {
  return std::to_string(b.b0) + " " + std::to_string(b.b1) + " " + std::to_string(b.b2);
}

}  // namespace

std::string volume_case_text(const VolumeCase& c) {
  using text::format_double;
  const Volume& v = c.volume;
  std::string t =
      "# tptd fuzz --volumes failure (docs/audit.md, \"Whole-volume fuzzing\"), replayed by\n"
      "# `tptd fuzz --volumes --replay FILE`: status open must fail with this reason, fixed must\n"
      "# certify.\n";
  t += "status " + c.status + "\n";
  if (!c.finding.empty()) t += "finding " + c.finding + "\n";
  t += "from " + c.from + "\n";
  t += std::string("check ") + (c.check.interval ? "interval_volume " : "isosurface ") +
       std::string(to_string(c.check.scheme)) + " " + format_double(c.check.a);
  if (c.check.interval) t += " " + format_double(c.check.b);
  t += "\norigin " + format_double(v.origin[0]) + " " + format_double(v.origin[1]) + " " +
       format_double(v.origin[2]) + "\ndims " + std::to_string(v.dims[0]) + " " +
       std::to_string(v.dims[1]) + " " + std::to_string(v.dims[2]) + "\nvalues";
  for (double x : v.values) t += " " + format_double(x);
  t += "\nreason " + c.reason + "\n";
  const VolumeOutcome out = check_volume(v, c.check);
  t += "trilinear " + betti_text(out.trilinear) + "\nmesh " +
       (out.mesh_claimed ? betti_text(out.mesh) : std::string("none")) + "\n";
  return t;
}

namespace {

double parse_number(const std::string& s, const std::string& path) {
  double v = 0;  // from_chars: subnormals read back exactly (std::stod throws on them)
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v))
    throw std::runtime_error(path + ": not a finite number: '" + s + "'");
  return v;
}

}  // namespace

VolumeCase read_volume_case(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  VolumeCase c;
  c.status.clear();
  bool have_check = false, have_dims = false, have_values = false;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream w(line);
    std::string key;
    w >> key;
    std::vector<std::string> items;
    for (std::string x; w >> x;) items.push_back(x);
    auto rest = [&] {
      std::string r;
      for (const auto& x : items) r += (r.empty() ? "" : " ") + x;
      return r;
    };
    if (key == "status")
      c.status = rest();
    else if (key == "finding")
      c.finding = rest();
    else if (key == "from")
      c.from = rest();
    else if (key == "reason")
      c.reason = rest();
    else if (key == "check") {
      if (items.size() < 3 || (items[0] != "isosurface" && items[0] != "interval_volume") ||
          !parse_scheme(items[1], c.check.scheme) ||
          items.size() != (items[0] == "isosurface" ? 3u : 4u))
        throw std::runtime_error(path + ": malformed check line");
      c.check.interval = items[0] == "interval_volume";
      c.check.a = parse_number(items[2], path);
      if (c.check.interval) c.check.b = parse_number(items[3], path);
      have_check = true;
    } else if (key == "origin") {
      if (items.size() != 3) throw std::runtime_error(path + ": origin needs 3 numbers");
      for (int a = 0; a < 3; ++a)
        c.volume.origin[std::size_t(a)] = parse_number(items[std::size_t(a)], path);
    } else if (key == "dims") {
      if (items.size() != 3) throw std::runtime_error(path + ": dims needs 3 counts");
      for (int a = 0; a < 3; ++a) {
        const double d = parse_number(items[std::size_t(a)], path);
        if (d < 2 || d > 64 || d != std::floor(d))
          throw std::runtime_error(path + ": dims must be 2..64");
        c.volume.dims[std::size_t(a)] = std::size_t(d);
      }
      have_dims = true;
    } else if (key == "values") {
      for (const auto& x : items) c.volume.values.push_back(parse_number(x, path));
      have_values = true;
    } else if (key != "trilinear" && key != "mesh") {
      throw std::runtime_error(path + ": unknown line '" + key + "'");
    }
  }
  if (!have_check || !have_dims || !have_values || c.reason.empty() ||
      (c.status != "open" && c.status != "fixed"))
    throw std::runtime_error(path + ": needs status (open|fixed), check, dims, values and reason");
  if (c.volume.values.size() != c.volume.dims[0] * c.volume.dims[1] * c.volume.dims[2])
    throw std::runtime_error(path + ": the value count does not match dims");
  return c;
}

std::string replay_volume_case(const VolumeCase& c) {
  const VolumeOutcome out = check_volume(c.volume, c.check);
  const std::string got = outcome_reason(out);
  if (c.status == "fixed")
    return got == "certified" ? "" : "status fixed but the check fails again (" + got + ")";
  if (got == c.reason) return "";
  if (got == "certified")
    return "status open but it certifies now: change the entry to status fixed";
  return "status open, reason " + c.reason + ", but the check gives " + got;
}

std::string write_case(const std::string& dir, const VolumeCase& c) {
  const std::string text = volume_case_text(c);
  std::uint64_t h = 1469598103934665603ull;
  const std::size_t body = text.find("\nstatus ");
  for (std::size_t i = body == std::string::npos ? 0 : body; i < text.size(); ++i)
    h = (h ^ std::uint8_t(text[i])) * 1099511628211ull;
  char name[32];
  std::snprintf(name, sizeof name, "%08llx", static_cast<unsigned long long>(h >> 32));
  const std::string path =
      dir + "/volume-" + std::string(to_string(c.check.scheme)) + "-" + name + ".vol";
  std::ifstream exists(path);
  if (!exists) {
    std::ofstream out(path);
    out << text;
    if (!out) throw std::runtime_error(path + ": cannot write");
  }
  return path;
}

}  // namespace tptd::fuzz
