// Points merged by exact coordinates (exact_point_merge.h): one open-addressing hash table of
// input indices, points taken in input order, so the first of equal points gets the next id.
#include "exact_point_merge.h"

#include <cstring>
#include <stdexcept>

namespace tptd::verify::detail {
namespace {

// The bits of a coordinate, -0 taken as 0 (equal values, equal bits: coordinates are finite).
std::uint64_t value_bits(double d) {
  d += 0.0;
  std::uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finalizer
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

std::uint64_t point_hash(const Point3& p) {
  return mix(value_bits(p[0]) ^ mix(value_bits(p[1]) ^ mix(value_bits(p[2]))));
}

}  // namespace

MergedPoints merge_exact_points(const std::vector<Point3>& points) {
  constexpr std::uint32_t kEmpty = UINT32_MAX;
  if (points.size() >= std::size_t(kEmpty))
    throw std::length_error("mesh_topology: too many points");
  std::size_t size = 16;
  while (size < points.size() + points.size() / 2) size *= 2;  // load at most 2/3
  const std::size_t mask = size - 1;
  std::vector<std::uint32_t> first(size, kEmpty);  // the first input point of each coordinate
  MergedPoints out;
  out.id.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point3& p = points[i];
    for (std::size_t slot = point_hash(p) & mask;; slot = (slot + 1) & mask) {
      const std::uint32_t f = first[slot];
      if (f == kEmpty) {
        first[slot] = std::uint32_t(i);
        out.id[i] = std::uint32_t(out.merged++);
        break;
      }
      if (points[f] == p) {  // std::array ==: element-wise double ==, so -0 == 0
        out.id[i] = out.id[f];
        ++out.duplicates;
        break;
      }
    }
  }
  if (out.duplicates == 0) out.id = {};
  return out;
}

}  // namespace tptd::verify::detail
