#pragma once
// Combinatorics of the unit cube: corner, face and edge numbering used everywhere.
//
// Corner k = x + 2y + 4z, so corner k sits at ((k>>0)&1, (k>>1)&1, (k>>2)&1).
// Face f: axis f/2 held at side f%2 (0: x=0, 1: x=1, 2: y=0, 3: y=1, 4: z=0, 5: z=1).
// A face's own 2D coordinates (u, v) run along its two free axes in increasing axis order
// (face x=*: u=y, v=z; face y=*: u=x, v=z; face z=*: u=x, v=y).
// Edge e = 4a + r runs along axis a; bit 0 of r is its coordinate on the lower of the two other
// axes, bit 1 on the higher (edge 1 joins corners 2 and 3, edge 4 joins 0 and 2).
//
// Start here: corner_position, face_corners_cyclic and cube_edge. Every `corner` (0-7), `face`
// (0-5) and `edge` (0-11) argument below is [in] and is not range-checked.
#include <array>

#include "tptd/geometry.h"

namespace tptd {

inline constexpr int kCorners = 8;
inline constexpr int kFaces = 6;
inline constexpr int kEdges = 12;

// @return  the corner's position, each coordinate 0 or 1
inline constexpr Point3 corner_position(int corner) {
  return {double(corner & 1), double((corner >> 1) & 1), double((corner >> 2) & 1)};
}

// The face's normal axis (0 x, 1 y, 2 z), the side it is held at (0 or 1), and the face across.
inline constexpr int face_axis(int face) {
  return face / 2;
}
inline constexpr int face_side(int face) {
  return face % 2;
}
inline constexpr int opposite_face(int face) {
  return face ^ 1;
}
// The two free axes of a face, in increasing order: {u_axis, v_axis}.
inline constexpr std::array<int, 2> face_free_axes(int face) {
  return {face_axis(face) == 0 ? 1 : 0, face_axis(face) == 2 ? 1 : 2};
}

// The corner of the face at local (u, v) in {0,1}^2.
// @param[in] u, v  0 or 1 (not checked)
inline constexpr int face_corner(int face, int u, int v) {
  const std::array<int, 2> free = face_free_axes(face);
  return (face_side(face) << face_axis(face)) | (u << free[0]) | (v << free[1]);
}

// The four corners of a face in cyclic order: (u,v) = (0,0), (1,0), (1,1), (0,1).
inline constexpr std::array<int, 4> face_corners_cyclic(int face) {
  return {face_corner(face, 0, 0), face_corner(face, 1, 0), face_corner(face, 1, 1),
          face_corner(face, 0, 1)};
}

// Point of face `face` at local coordinates (u, v).
// @param[in] u, v  local coordinates (any doubles; [0, 1] lies on the face)
// @return  the point in cube coordinates (the face's normal coordinate is its side)
Point3 face_point(int face, double u, double v);

// The diagonal used on a face without a face saddle (by 6-fold, TPTD, STD, CTD): it joins the
// face's lowest-numbered and highest-numbered corners, local (0,0)-(1,1). This is the diagonal of
// the Freudenthal/Kuhn 6-fold decomposition around the cube diagonal 0-7, so it is the same in
// every cell and neighbouring cells agree on it.
inline constexpr std::array<int, 2> kuhn_face_diagonal(int face) {
  return {face_corner(face, 0, 0), face_corner(face, 1, 1)};
}

// Cube edges: edge e joins corners cube_edge(e)[0] < cube_edge(e)[1].
std::array<int, 2> cube_edge(int edge);
// The two faces that contain edge e, in increasing order.
std::array<int, 2> edge_faces(int edge);
// The three faces that contain a corner, ordered by axis (x-face, y-face, z-face).
std::array<int, 3> corner_faces(int corner);

}  // namespace tptd
