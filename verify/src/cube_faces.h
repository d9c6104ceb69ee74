#pragma once
// Internal to verify/: the oracle's own numbering of the cube's faces (recomputed here, never taken
// from core, so that a wrong table in core cannot hide in the checks). Corner k is at
// (k & 1, (k >> 1) & 1, (k >> 2) & 1); face f fixes axis f / 2 at side f % 2; its free axes (u, v)
// are the other two in increasing order.
#include <array>

namespace tptd::verify::detail {

inline std::array<int, 2> free_axes(int f) {
  const int a = f / 2;
  return a == 0   ? std::array<int, 2>{1, 2}
         : a == 1 ? std::array<int, 2>{0, 2}
                  : std::array<int, 2>{0, 1};
}

// The corner of face f at local (u, v) in {0,1}^2.
inline int face_corner_at(int f, int u, int v) {
  const auto fa = free_axes(f);
  return ((f % 2) << (f / 2)) | (u << fa[0]) | (v << fa[1]);
}

// The four corners of face f in cyclic order: (u,v) = (0,0), (1,0), (1,1), (0,1).
inline std::array<int, 4> face_cycle(int f) {
  return {face_corner_at(f, 0, 0), face_corner_at(f, 1, 0), face_corner_at(f, 1, 1),
          face_corner_at(f, 0, 1)};
}

// The three faces that contain corner k, one per axis.
inline std::array<int, 3> corner_faces(int k) {
  return {(k & 1), 2 + ((k >> 1) & 1), 4 + ((k >> 2) & 1)};
}

}  // namespace tptd::verify::detail
