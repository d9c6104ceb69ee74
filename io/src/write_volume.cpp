#include "tptd/io/write_volume.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstring>

#include "io_internal.h"
#include "tptd/io/atomic_file.h"

namespace tptd::io {

namespace {

std::string exact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void write_values(AtomicFile& f, const std::vector<double>& values) {
  std::vector<unsigned char> buf;
  const std::size_t chunk = 1 << 14;
  for (std::size_t i = 0; i < values.size(); i += chunk) {
    const std::size_t n = std::min(chunk, values.size() - i);
    buf.resize(8 * n);
    std::memcpy(buf.data(), values.data() + i, 8 * n);
    if constexpr (std::endian::native == std::endian::big)
      for (std::size_t k = 0; k < n; ++k)
        std::reverse(buf.begin() + 8 * k, buf.begin() + 8 * k + 8);
    f.write(buf.data(), buf.size());
  }
}

}  // namespace

void write_volume(const std::string& path, const Volume& v) {
  const std::size_t n = v.dims[0] * v.dims[1] * v.dims[2];
  if (v.dims[0] == 0 || v.dims[1] == 0 || v.dims[2] == 0 || v.values.size() != n)
    throw OutputError(path + ": volume has " + std::to_string(v.values.size()) +
                      " values for dims " + std::to_string(v.dims[0]) + "x" +
                      std::to_string(v.dims[1]) + "x" + std::to_string(v.dims[2]));
  const bool vti = detail::ends_with_ci(path, ".vti");
  if (!vti && !detail::ends_with_ci(path, ".nrrd"))
    throw OutputError(path + ": unknown volume format for writing (expected .vti or .nrrd)");
  AtomicFile f(path);
  const std::string d =
      std::to_string(v.dims[0]) + " " + std::to_string(v.dims[1]) + " " + std::to_string(v.dims[2]);
  if (vti) {
    const std::string extent = "0 " + std::to_string(v.dims[0] - 1) + " 0 " +
                               std::to_string(v.dims[1] - 1) + " 0 " +
                               std::to_string(v.dims[2] - 1);
    f.write(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" "
        "byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\">\n  <ImageData WholeExtent=\"" +
        extent + "\" Origin=\"" + exact(v.origin[0]) + " " + exact(v.origin[1]) + " " +
        exact(v.origin[2]) + "\" Spacing=\"" + exact(v.spacing[0]) + " " + exact(v.spacing[1]) +
        " " + exact(v.spacing[2]) + "\">\n    <Piece Extent=\"" + extent +
        "\">\n      <PointData Scalars=\"value\">\n        <DataArray type=\"Float64\" "
        "Name=\"value\" "
        "format=\"appended\" offset=\"0\"/>\n      </PointData>\n    </Piece>\n  </ImageData>\n"
        "  <AppendedData encoding=\"raw\">\n   _");
    std::uint64_t bytes = 8 * static_cast<std::uint64_t>(n);
    unsigned char h[8];
    std::memcpy(h, &bytes, 8);
    if constexpr (std::endian::native == std::endian::big) std::reverse(h, h + 8);
    f.write(h, 8);
    write_values(f, v.values);
    f.write("\n  </AppendedData>\n</VTKFile>\n");
  } else {
    f.write("NRRD0004\ntype: double\ndimension: 3\nsizes: " + d +
            "\nencoding: raw\nendian: little\nspacings: " + exact(v.spacing[0]) + " " +
            exact(v.spacing[1]) + " " + exact(v.spacing[2]) +
            "\nspace dimension: 3\n"
            "space origin: (" +
            exact(v.origin[0]) + "," + exact(v.origin[1]) + "," + exact(v.origin[2]) + ")\n\n");
    write_values(f, v.values);
  }
  f.commit();
}

}  // namespace tptd::io
