#include "tptd/cube.h"

namespace tptd {

Point3 face_point(int face, double u, double v) {
  Point3 p{};
  const auto [ua, va] = face_free_axes(face);
  p[face_axis(face)] = face_side(face);
  p[ua] = u;
  p[va] = v;
  return p;
}

std::array<int, 2> cube_edge(int edge) {
  // Edges 0-3 along x, 4-7 along y, 8-11 along z; within an axis by the other two bits.
  const int axis = edge / 4, rest = edge % 4;
  const int others[3][2] = {{1, 2}, {0, 2}, {0, 1}};
  const int base = ((rest & 1) << others[axis][0]) | (((rest >> 1) & 1) << others[axis][1]);
  return {base, base | (1 << axis)};
}

std::array<int, 2> edge_faces(int edge) {
  const auto [a, b] = cube_edge(edge);
  (void)b;
  const int axis = edge / 4;
  const int others[3][2] = {{1, 2}, {0, 2}, {0, 1}};
  const int f0 = 2 * others[axis][0] + ((a >> others[axis][0]) & 1);
  const int f1 = 2 * others[axis][1] + ((a >> others[axis][1]) & 1);
  return {f0, f1};
}

std::array<int, 3> corner_faces(int corner) {
  return {0 + (corner & 1), 2 + ((corner >> 1) & 1), 4 + ((corner >> 2) & 1)};
}

}  // namespace tptd
