// VTK XML ImageData (.vti): one piece covering the whole extent; the point-data array named by
// PointData's Scalars attribute (else the first one) with one component.
#include <cmath>

#include "volume_layout.h"
#include "vtk_xml.h"

namespace tptd::io {

using detail::fail;
using detail::quote;

Volume read_vti(const std::string& path) {
  const detail::VtkXml x = detail::scan_vtk_xml(path, "ImageData");
  if (x.pieces.size() > 1)
    fail(path,
         "VTK ImageData with " + std::to_string(x.pieces.size()) + " pieces is not supported");
  const detail::Tag& image = *x.dataset;
  const std::string* we = image.attr("WholeExtent");
  if (!we) fail(path, "VTK ImageData has no WholeExtent");
  const auto extent = detail::vtk_numbers(*we, 6, path, "WholeExtent");
  std::array<std::size_t, 3> dims{};
  for (int a = 0; a < 3; ++a) {
    const double lo = extent[2 * a], hi = extent[2 * a + 1];
    if (lo != std::floor(lo) || hi != std::floor(hi) || hi < lo || std::fabs(lo) > 1e15 ||
        std::fabs(hi) > 1e15)
      fail(path, "bad VTK WholeExtent " + quote(*we));
    dims[a] = static_cast<std::size_t>(hi - lo) + 1;
  }
  std::array<double, 3> spacing{1, 1, 1}, origin{0, 0, 0};
  if (const std::string* s = image.attr("Spacing")) {
    const auto v = detail::vtk_numbers(*s, 3, path, "Spacing");
    spacing = {v[0], v[1], v[2]};
  }
  if (const std::string* o = image.attr("Origin")) {
    const auto v = detail::vtk_numbers(*o, 3, path, "Origin");
    origin = {v[0], v[1], v[2]};
  }
  for (int a = 0; a < 3; ++a) origin[a] += extent[2 * a] * spacing[a];

  const detail::VtkArray* chosen = nullptr;
  if (!x.point_scalars.empty()) {
    chosen = x.find("PointData", x.point_scalars);
    if (!chosen)
      fail(path, "VTK PointData Scalars " + quote(x.point_scalars) + " names no DataArray");
  } else {
    for (const auto& a : x.arrays)
      if (a.section == "PointData") {
        chosen = &a;
        break;
      }
  }
  if (!chosen) fail(path, "VTK ImageData has no point data array");
  const std::size_t n = detail::checked_sample_count(dims, path);
  if (const std::string* t = chosen->tag.attr("type"); t && (*t == "Int64" || *t == "UInt64"))
    fail(path, "unsupported VTK DataArray type " + quote(*t) +
                   " (64-bit integers do not convert exactly)");
  Samples values = detail::decode_vtk_samples(x, *chosen, n, 1, "point data");
  return detail::make_volume(dims, spacing, origin, std::move(values), path);
}

}  // namespace tptd::io
