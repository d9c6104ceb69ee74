#pragma once
// The two shapes the mesh-reader tests write by hand in every format: a tetrahedron and the
// surface of the unit cube (8 corners k = x + 2y + 4z, 6 outward quads), with the meshes a
// reader must give back, written out here (not computed by the code under test).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tptd/mesh.h"

namespace tptd::io::test {

// Tetrahedron corners (exact in float32 and in short decimals).
inline const std::vector<Point3> kTetPoints = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0.25, 1}};
inline const std::array<std::uint32_t, 4> kTet = {0, 1, 2, 3};

inline const std::vector<Point3> kCubePoints = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                                {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
// Outward quads (z=0, z=1, y=0, y=1, x=0, x=1).
inline const std::vector<std::array<std::uint32_t, 4>> kCubeQuads = {
    {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
// The quads fanned from their first vertex: what a reader gives back for them.
inline const std::vector<std::array<std::uint32_t, 3>> kCubeTriangles = {
    {0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
    {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};

// Shortest decimal text of a double (exact round trip).
std::string num(double v);

// The cube corners' text "x y z" per line, with `suffix` after each.
std::string cube_vertex_lines(const std::string& prefix = "", const std::string& suffix = "");

// Expects exactly the cube surface (points in kCubePoints order, kCubeTriangles).
void expect_cube(const TriMesh& m, const std::string& label);
// Expects the cube surface with a separate point per triangle corner (STL): the same triangles
// by position.
void expect_cube_by_position(const TriMesh& m, const std::string& label);
// Expects exactly the tetrahedron.
void expect_tet(const TetMesh& m, const std::string& label);

// Hand-made files (mesh_sample_files.cpp).
// Binary PLY cube: coordinates of type `coord` (float, double or short), a double "value" per
// vertex (0, 0.5, 1, ...), an ignored "edge" element, quads as lists of count_type/index_type.
std::string binary_ply_cube(bool big, const std::string& coord, const std::string& count_type,
                            const std::string& index_type);
std::string stl_ascii_cube();
// Binary STL of the cube's 12 triangles; the 80-byte header starts with `header`.
std::string stl_binary_cube(const std::string& header);
// Binary legacy VTK UNSTRUCTURED_GRID: the tet and a triangle (0 2 1), point SCALARS
// 1.5 2.5 3.5 4.5; version 5.1 layout (OFFSETS/CONNECTIVITY) or 3.0 (counts).
std::string vtk_binary_tet(bool v5);
// Gmsh 2.2: nodes tagged 10..40, a point element, a triangle and the tet (element 104); NodeData
// "value" 0 0.25 0.5 0.75 and ElementData "case" 17.
std::string msh22_tet(bool binary);
// Gmsh 4.1: sparse node tags (2, 4, ...) in two entity blocks; the tet and a triangle, or (with
// `surface`) the cube's quads.
std::string msh41(bool binary, bool big, bool surface);

}  // namespace tptd::io::test
