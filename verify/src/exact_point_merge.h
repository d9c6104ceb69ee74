#pragma once
// Internal to verify/: points merged by exact coordinates (doubles compared as values, so
// -0 == 0), for mesh_topology.cpp. Merged ids are given in order of first appearance.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tptd/geometry.h"

namespace tptd::verify::detail {

struct MergedPoints {
  std::vector<std::uint32_t> id;  // per input point, its merged id; empty when no two are equal
  std::size_t merged = 0;         // merged points
  std::size_t duplicates = 0;     // input points equal to an earlier one
};

// @param[in] points  finite coordinates, fewer than 2^32 - 1 of them
MergedPoints merge_exact_points(const std::vector<Point3>& points);

}  // namespace tptd::verify::detail
