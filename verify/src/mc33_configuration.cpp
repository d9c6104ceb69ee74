// The name of the Marching Cubes 33 configuration (Chernyaev 1995) of one isovalue interval, from
// the corner signs, the exact face tests and method C's Betti numbers of S. No CGAL here: the
// inputs are levels and Betti numbers. Configurations are counted up to the 24 rotations and
// complement, so 11/14 and 12.2/12.3 are mirror images of each other.
#include <algorithm>
#include <string>

#include "cube_faces.h"
#include "tptd/verify/topology.h"

namespace tptd::verify {
namespace {

using detail::corner_faces;
using detail::face_cycle;

// Lorensen's 15 sign classes: the orbit of the positive-corner mask under the 24 rotations of the
// cube and complementation, numbered by representatives.
std::array<int, 256> make_case_table() {
  std::array<int, 256> table;
  table.fill(-1);
  std::vector<std::array<int, 8>> rotations;  // corner permutations: axis permutations, reflections
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  const int perm_parity[6] = {0, 1, 1, 0, 0, 1};
  for (int pi = 0; pi < 6; ++pi)
    for (int refl = 0; refl < 8; ++refl) {
      // proper rotations only (11 and 14 are mirror images)
      if ((perm_parity[pi] + __builtin_popcount(refl)) % 2) continue;
      const auto& pm = perms[pi];
      std::array<int, 8> s;
      for (int k = 0; k < 8; ++k) {
        int img = 0;
        for (int i = 0; i < 3; ++i) img |= (((k >> pm[i]) & 1) ^ ((refl >> i) & 1)) << i;
        s[k] = img;
      }
      rotations.push_back(s);
    }
  // Representatives (corner k = x + 2y + 4z) of Lorensen's cases 0..14.
  const int reps[15] = {0x00, 0x01, 0x03, 0x09, 0x81, 0x07, 0x83, 0x16,
                        0x0f, 0x17, 0xc3, 0x47, 0x1e, 0x69, 0x8b};
  for (int c = 0; c < 15; ++c)
    for (int comp = 0; comp < 2; ++comp)
      for (const auto& s : rotations) {
        int m = 0;
        for (int k = 0; k < 8; ++k)
          if (reps[c] >> k & 1) m |= 1 << s[k];
        if (comp) m ^= 0xff;
        if (table[m] < 0) table[m] = c;
      }
  return table;
}

int lorensen_case(int mask) {
  static const std::array<int, 256> table = make_case_table();
  return table[mask];
}

bool adjacent(int a, int b) {
  return __builtin_popcount(unsigned(a ^ b)) == 1;
}

// The face on which corners a and b are a diagonal, -1 if none.
int face_of_diagonal(int a, int b) {
  for (int f = 0; f < 6; ++f) {
    const auto c = face_cycle(f);
    if ((c[0] == a && c[2] == b) || (c[2] == a && c[0] == b) || (c[1] == a && c[3] == b) ||
        (c[3] == a && c[1] == b))
      return f;
  }
  return -1;
}

// Sign of det[p - m, q - m, r - m] for corners m, p, q, r at their positions in the unit cube.
int orientation(int m, int p, int q, int r) {
  auto d = [&](int k, int i) { return ((k >> i) & 1) - ((m >> i) & 1); };
  const int det = d(p, 0) * (d(q, 1) * d(r, 2) - d(q, 2) * d(r, 1)) -
                  d(p, 1) * (d(q, 0) * d(r, 2) - d(q, 2) * d(r, 0)) +
                  d(p, 2) * (d(q, 0) * d(r, 1) - d(q, 1) * d(r, 0));
  return (det > 0) - (det < 0);
}

// Case 12 with mixed face tests: 12.2 and 12.3 are mirror images. The marked corners are a chain
// a-m-b on one face plus the corner i opposite m; i is joined on a face to x (one of a, b), y is
// the other. Convention: 12.2 when det[x-m, y-m, i-m] > 0, 12.3 when < 0.
std::string name_12_mixed(int marked, const std::array<int, 6>& j) {
  int i = -1;
  for (int k = 0; k < 8; ++k) {
    if (!((marked >> k) & 1)) continue;
    bool lonely = true;
    for (int l = 0; l < 8; ++l)
      if (l != k && ((marked >> l) & 1) && adjacent(k, l)) lonely = false;
    if (lonely) i = k;
  }
  if (i < 0) return "?12 (unexpected)";
  const int m = 7 - i;
  int x = -1, y = -1;
  for (int k = 0; k < 8; ++k) {
    if (!((marked >> k) & 1) || k == i || k == m) continue;
    const int f = face_of_diagonal(i, k);
    if (f >= 0 && j[f] == 1)
      x = k;
    else
      y = k;
  }
  if (x < 0 || y < 0) return "?12 (unexpected)";
  return orientation(m, x, y, i) > 0 ? "12.2" : "12.3";
}

// Case 13 (marked: positive). jp joined faces; the complement maps jp to 6 - jp.
std::string name_13(int marked, const std::array<int, 6>& j, int b0) {
  int jp = 0;
  for (int f = 0; f < 6; ++f) jp += j[f] == 1;
  const int k = std::min(jp, 6 - jp);
  if (k == 0) return "13.1";
  if (k == 1) return "13.2";
  if (k == 2) {
    // two joined (or two not joined) faces: adjacent -> 13.3, opposite -> unlisted
    int a = -1, b = -1;
    for (int f = 0; f < 6; ++f)
      if ((j[f] == 1) == (jp == 2)) (a < 0 ? a : b) = f;
    return (a ^ 1) == b ? "?13 (two opposite faces)" : "13.3";
  }
  // three joined faces: around one corner, or a strip (two opposite + one)
  int corner = -1;
  for (int cc = 0; cc < 8; ++cc) {
    const auto fs = corner_faces(cc);
    if (j[fs[0]] == 1 && j[fs[1]] == 1 && j[fs[2]] == 1) corner = cc;
  }
  if (corner < 0) return "?13 (three faces in a strip)";
  if ((marked >> corner) & 1) return "13.4";  // around a corner of the joined sign
  return b0 == 3 ? "13.5.1" : "13.5.2";
}

}  // namespace

const std::vector<std::string>& mc33_configuration_names() {
  static const std::vector<std::string> names = {
      "1",     "2",      "3.1",    "3.2",  "4.1.1", "4.1.2",  "5",      "6.1.1",
      "6.1.2", "6.2",    "7.1",    "7.2",  "7.3",   "7.4.1",  "7.4.2",  "8",
      "9",     "10.1.1", "10.1.2", "10.2", "11",    "12.1.1", "12.1.2", "12.2",
      "12.3",  "13.1",   "13.2",   "13.3", "13.4",  "13.5.1", "13.5.2", "14"};
  return names;
}

Betti mc33_expected_surface(const std::string& n) {
  if (n == "0") return {0, 0, 0};
  if (n == "4.1.2" || n == "6.1.2" || n == "7.4.2" || n == "10.1.2" || n == "12.1.2")
    return {1, 1, 0};
  if (n == "13.5.2") return {2, 1, 0};
  if (n == "3.1" || n == "4.1.1" || n == "6.1.1" || n == "7.2" || n == "7.4.1" || n == "10.1.1" ||
      n == "12.1.1" || n == "13.3")
    return {2, 0, 0};
  if (n == "7.1" || n == "13.2" || n == "13.5.1") return {3, 0, 0};
  if (n == "13.1") return {4, 0, 0};
  return {1, 0, 0};
}

Mc33Configuration mc33_configuration(int mask, const std::array<int, 6>& joined,
                                     const Topology& c) {
  Mc33Configuration r;
  r.lorensen = lorensen_case(mask);
  r.surface = c.surface;
  const int pos = __builtin_popcount(unsigned(mask));
  // Marked corners: the minority sign (positive for 4-4 patterns).
  const bool marked_positive = pos <= 4;
  const int marked = marked_positive ? mask : (mask ^ 0xff);
  std::array<int, 6> j{};  // 1 marked corners joined on face f, 0 not, -1 not ambiguous
  for (int f = 0; f < 6; ++f) {
    j[f] = joined[f] < 0 ? -1 : (marked_positive ? joined[f] : 1 - joined[f]);
    if (j[f] >= 0) {
      ++r.ambiguous_faces;
      r.joined_faces += j[f];
    }
  }
  if (!c.decided()) {
    r.name = "?" + std::to_string(r.lorensen) + " (method C undecided)";
    return r;
  }
  const int b0 = c.surface.b0;
  const int J = r.joined_faces;
  std::string n;
  switch (r.lorensen) {
    case 3:
      n = J ? "3.2" : "3.1";
      break;
    case 4:
      n = b0 == 2 ? "4.1.1" : "4.1.2";
      break;
    case 6:
      n = J ? "6.2" : (b0 == 2 ? "6.1.1" : "6.1.2");
      break;
    case 7:
      n = J == 0 ? "7.1" : J == 1 ? "7.2" : J == 2 ? "7.3" : (b0 == 2 ? "7.4.1" : "7.4.2");
      break;
    case 10:
      n = J == 1 ? "10.2" : (b0 == 2 ? "10.1.1" : "10.1.2");
      break;
    case 12:
      n = J == 1 ? name_12_mixed(marked, j) : (b0 == 2 ? "12.1.1" : "12.1.2");
      break;
    case 13:
      n = name_13(marked, j, b0);
      break;
    default:
      n = r.lorensen >= 0 ? std::to_string(r.lorensen) : "?";
      break;
  }
  if (n[0] != '?' && n != "0" && !(mc33_expected_surface(n) == c.surface))
    n = "?" + n + " with S b0=" + std::to_string(c.surface.b0) +
        " b1=" + std::to_string(c.surface.b1);
  r.name = n;
  return r;
}

Mc33Configuration mc33_configuration(const ExactAnalysis& a, int interval,
                                     const Topology& method_c) {
  int mask = 0;
  for (int k = 0; k < 8; ++k)
    if (a.corner_level[k] >= interval) mask |= 1 << k;
  std::array<int, 6> joined;
  for (int f = 0; f < 6; ++f) {
    const auto c = face_cycle(f);
    auto up = [&](int k) { return (mask >> k) & 1; };
    const bool ambiguous = up(c[0]) == up(c[2]) && up(c[1]) == up(c[3]) && up(c[0]) != up(c[1]);
    joined[f] = ambiguous ? (a.face[f].level >= interval ? 1 : 0) : -1;
  }
  return mc33_configuration(mask, joined, method_c);
}

}  // namespace tptd::verify
