#include "tptd/cases/symmetry.h"

#include <algorithm>
#include <stdexcept>

#include "tptd/cube.h"

namespace tptd::cases {
namespace {

int permutation_sign(const std::array<int, 3>& p) {
  int inv = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) inv += p[i] > p[j];
  return inv % 2 ? -1 : 1;
}

CubeSymmetry make(const std::array<int, 3>& axis, int flip) {
  CubeSymmetry g;
  g.axis = axis;
  g.flip = flip;
  g.determinant = permutation_sign(axis) * (__builtin_popcount(unsigned(flip)) % 2 ? -1 : 1);
  for (int k = 0; k < 8; ++k) {
    int img = 0;
    for (int i = 0; i < 3; ++i) img |= (((k >> axis[i]) & 1) ^ ((flip >> i) & 1)) << i;
    g.corner[k] = img;
  }
  for (int f = 0; f < 6; ++f) {
    const int a = face_axis(f), s = face_side(f);
    for (int i = 0; i < 3; ++i)
      if (axis[i] == a) g.face[f] = 2 * i + (s ^ ((flip >> i) & 1));
  }
  for (int e = 0; e < 12; ++e) {
    const auto c = cube_edge(e);
    const int a = std::min(g.corner[c[0]], g.corner[c[1]]),
              b = std::max(g.corner[c[0]], g.corner[c[1]]);
    for (int e2 = 0; e2 < 12; ++e2)
      if (cube_edge(e2)[0] == a && cube_edge(e2)[1] == b) g.edge[e] = e2;
  }
  return g;
}

std::vector<CubeSymmetry> build() {
  std::vector<CubeSymmetry> all;
  std::array<int, 3> p{0, 1, 2};
  std::vector<CubeSymmetry> rot, refl;
  do {
    for (int flip = 0; flip < 8; ++flip) {
      CubeSymmetry g = make(p, flip);
      (g.determinant > 0 ? rot : refl).push_back(g);
    }
  } while (std::next_permutation(p.begin(), p.end()));
  all = rot;
  all.insert(all.end(), refl.begin(), refl.end());
  for (int i = 0; i < int(all.size()); ++i) all[i].index = i;
  return all;
}

}  // namespace

std::string CubeSymmetry::name() const {
  std::string s = "(x,y,z)->(";
  for (int i = 0; i < 3; ++i) {
    if (i) s += ",";
    if ((flip >> i) & 1) s += "1-";
    s += char('x' + axis[i]);
  }
  return s + ")";
}

const std::vector<CubeSymmetry>& cube_symmetries() {
  static const std::vector<CubeSymmetry> all = build();
  return all;
}

const CubeSymmetry& compose(const CubeSymmetry& g, const CubeSymmetry& h) {
  for (const auto& c : cube_symmetries()) {
    bool same = true;
    for (int k = 0; k < 8; ++k) same &= c.corner[k] == h.corner[g.corner[k]];
    if (same) return c;
  }
  throw std::logic_error("compose: not closed");
}

const CubeSymmetry& inverse(const CubeSymmetry& g) {
  for (const auto& c : cube_symmetries())
    if (compose(g, c).index == 0) return c;
  throw std::logic_error("inverse: none");
}

Cell transform_cell(const Cell& cell, const CubeSymmetry& g, bool complement) {
  Cell out;
  for (int k = 0; k < 8; ++k)
    out.values[g.corner[k]] = complement ? -cell.values[k] : cell.values[k];
  return out;
}

int transform_mask(int mask, const CubeSymmetry& g, bool complement) {
  int m = 0;
  for (int k = 0; k < 8; ++k)
    if ((mask >> k) & 1) m |= 1 << g.corner[k];
  return complement ? m ^ 0xff : m;
}

namespace {

std::array<SignClassEntry, 256> build_classes(SignGroup group) {
  const auto& syms = cube_symmetries();
  const int nsym = group == SignGroup::rotations_complement ? 24 : 48;
  const bool with_complement = group != SignGroup::full48;
  std::array<SignClassEntry, 256> t{};
  std::vector<int> reps;
  for (int m = 0; m < 256; ++m) {
    SignClassEntry& e = t[m];
    e.mask = m;
    int best = 256;
    std::vector<int> orbit;
    for (int comp = 0; comp < (with_complement ? 2 : 1); ++comp)
      for (int s = 0; s < nsym; ++s) {
        const int img = transform_mask(m, syms[s], comp);
        orbit.push_back(img);
        if (img < best) {
          best = img;
          e.to_representative = {s, comp == 1};
        }
      }
    std::sort(orbit.begin(), orbit.end());
    e.orbit_size = int(std::unique(orbit.begin(), orbit.end()) - orbit.begin());
    e.representative = best;
    if (std::find(reps.begin(), reps.end(), best) == reps.end()) reps.push_back(best);
  }
  std::sort(reps.begin(), reps.end());
  for (auto& e : t)
    e.class_index = int(std::find(reps.begin(), reps.end(), e.representative) - reps.begin());
  return t;
}

constexpr int kLorensenReps[15] = {0x00, 0x01, 0x03, 0x09, 0x81, 0x07, 0x83, 0x16,
                                   0x0f, 0x17, 0xc3, 0x47, 0x1e, 0x69, 0x8b};

}  // namespace

const std::array<SignClassEntry, 256>& sign_classes(SignGroup group) {
  static const std::array<SignClassEntry, 256> a = build_classes(SignGroup::full48);
  static const std::array<SignClassEntry, 256> b = build_classes(SignGroup::full48_complement);
  static const std::array<SignClassEntry, 256> c = build_classes(SignGroup::rotations_complement);
  switch (group) {
    case SignGroup::full48:
      return a;
    case SignGroup::full48_complement:
      return b;
    default:
      return c;
  }
}

int sign_class_count(SignGroup group) {
  int n = 0;
  for (const auto& e : sign_classes(group)) n = std::max(n, e.class_index + 1);
  return n;
}

int lorensen_representative(int c) {
  return kLorensenReps[c];
}

int lorensen_case(int mask) {
  static const std::array<int, 256> table = [] {
    std::array<int, 256> t;
    const auto& cls = sign_classes(SignGroup::rotations_complement);
    for (int m = 0; m < 256; ++m) {
      t[m] = -1;
      for (int c = 0; c < 15; ++c)
        if (cls[kLorensenReps[c]].representative == cls[m].representative) t[m] = c;
    }
    return t;
  }();
  return table[mask];
}

std::string corner_list(int mask) {
  std::string s = "{";
  for (int k = 0; k < 8; ++k)
    if ((mask >> k) & 1) {
      if (s.size() > 1) s += ",";
      s += char('0' + k);
    }
  return s + "}";
}

}  // namespace tptd::cases
