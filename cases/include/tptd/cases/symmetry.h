#pragma once
// The 48 symmetries of the cube (24 rotations and 24 rotation-reflections) acting on corners, faces
// and edges, plus complement (F -> -F, w -> -w), and the 256 corner sign patterns with their
// classes.
//
// A symmetry maps the point x to y with y[i] = x[axis[i]] (or 1 - x[axis[i]] when bit i of flip is
// set). Corner k goes to corner(k), face f to face(f), edge e to edge(e). A cell transformed by g
// has values w[g.corner(k)] = v[k] (so the transformed F is F o g^-1).
//
// Start here: cube_symmetries(), transform_cell, and sign_classes / lorensen_case for the 256
// sign patterns. Every table is built once, on first use, in static storage.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tptd/cell.h"

namespace tptd::cases {

struct CubeSymmetry {
  int index = 0;                     // 0..47; 0 is the identity; rotations first (0..23)
  std::array<int, 3> axis{0, 1, 2};  // new axis i is old axis axis[i]
  int flip = 0;                      // bit i: new axis i is reflected
  int determinant = 1;               // +1 rotation, -1 rotation-reflection
  std::array<int, 8> corner{};       // corner k -> corner[k]
  std::array<int, 6> face{};         // face f -> face[f]
  std::array<int, 12> edge{};        // edge e -> edge[e] (cube.h's numbering)
  std::string name() const;          // e.g. "(x,y,z)->(1-y,x,z)"
};

// All 48, rotations (determinant +1) first, each group in lexicographic (axis, flip) order.
const std::vector<CubeSymmetry>& cube_symmetries();
// @param[in] g  an element of cube_symmetries()
// @return  the element of cube_symmetries() that undoes g
const CubeSymmetry& inverse(const CubeSymmetry& g);
// g then h (first g, then h).
// @param[in] g, h  elements of cube_symmetries()
// @return  the element with corner[k] == h.corner[g.corner[k]]
const CubeSymmetry& compose(const CubeSymmetry& g, const CubeSymmetry& h);

// A symmetry optionally followed by complement.
struct SignTransform {
  int symmetry = 0;         // index into cube_symmetries()
  bool complement = false;  // then F -> -F
};

// @param[in] cell        the eight corner values
// @param[in] g           the symmetry
// @param[in] complement  also negate every value
// @return  the transformed cell (see above)
Cell transform_cell(const Cell& cell, const CubeSymmetry& g, bool complement = false);
// Bit k of mask: corner k is positive (value > isovalue).
// @param[in] mask        0..255
// @param[in] g           the symmetry
// @param[in] complement  also flip every bit
// @return  the transformed mask: bit g.corner[k] set where bit k was (all bits flipped with
//          complement)
int transform_mask(int mask, const CubeSymmetry& g, bool complement = false);

enum class SignGroup : unsigned char {
  full48,               // 48 symmetries
  full48_complement,    // 48 symmetries and complement (14 classes)
  rotations_complement  // 24 rotations and complement (15 classes: Lorensen's cases 0-14)
};

struct SignClassEntry {
  int mask = 0;
  int representative = 0;           // the smallest mask in the class
  int class_index = 0;              // classes numbered by increasing representative
  SignTransform to_representative;  // first transform (in enumeration order) mapping mask to it
  int orbit_size = 0;
};

// Table of the 256 masks for one group.
// @param[in] group  the group acting
// @return  entry m for mask m
const std::array<SignClassEntry, 256>& sign_classes(SignGroup group);
// @return  the number of classes under the group
int sign_class_count(SignGroup group);

// Lorensen's case number 0..14 of a mask (rotations and complement); 11 and 14 are mirror images.
// @param[in] mask  0..255 (not checked)
int lorensen_case(int mask);
// The conventional representative mask of Lorensen's case c (the same ones the oracle uses).
// @param[in] c  0..14 (not checked)
int lorensen_representative(int c);

// @param[in] mask  bit k: corner k is listed
std::string corner_list(int mask);  // "{0,3,5}"

}  // namespace tptd::cases
