#pragma once
// Points in the unit cube and the orientation convention shared by every scheme.
// Start here: Point3 (x, y, z) and signed_volume6.
#include <array>

namespace tptd {

using Point3 = std::array<double, 3>;

// Six times the signed volume of tetrahedron (a, b, c, d): det[b-a, c-a, d-a].
// A tetrahedron is "positively oriented" when this is > 0.
// @param[in] a, b, c, d  the tetrahedron's vertices
// @return  the determinant, evaluated in double (not exact)
double signed_volume6(const Point3& a, const Point3& b, const Point3& c, const Point3& d);

}  // namespace tptd
