#include "array_volume.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace tptd::python {

py::array real_array(py::handle obj, std::string_view what) {
  py::array a = py::module_::import("numpy").attr("asarray")(obj);
  const char kind = a.dtype().kind();
  if (kind != 'b' && kind != 'i' && kind != 'u' && kind != 'f') {
    throw py::type_error(std::string(what) + ": expected real numbers, got an array of dtype " +
                         std::string(py::str(a.dtype())));
  }
  return a;
}

Volume volume_from_array(py::handle obj, const std::array<double, 3>& spacing,
                         const std::array<double, 3>& origin) {
  const py::array a = real_array(obj, "a");
  if (a.ndim() != 3) {
    throw py::value_error("a: expected a 3-d array a[z, y, x], got a " + std::to_string(a.ndim()) +
                          "-d array");
  }
  // numpy does the conversion from any dtype, byte order, memory order and strides.
  const auto c = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!c) throw py::error_already_set();
  Volume v;
  v.dims = {std::size_t(c.shape(2)), std::size_t(c.shape(1)), std::size_t(c.shape(0))};
  v.spacing = spacing;
  v.origin = origin;
  const std::size_t n = std::size_t(c.size());
  const double* data = c.data();
  py::gil_scoped_release unlocked;
  // C order of a[z, y, x] is x fastest: index i + nx*(j + ny*k), the Volume's own order.
  std::vector<double> values(n);
  if (n) std::memcpy(values.data(), data, n * sizeof(double));
  v.values = std::move(values);
  return v;
}

py::array_t<double> array_from_volume(Volume&& volume) {
  const auto [nx, ny, nz] = volume.dims;
  // float64 samples move into the array; samples of any other type are converted.
  return array_owning<double>(std::move(volume.values).to_doubles(),
                              {py::ssize_t(nz), py::ssize_t(ny), py::ssize_t(nx)});
}

std::array<double, 3> xyz_triple(py::handle obj, std::string_view what) {
  const py::array a = real_array(obj, what);
  if (a.ndim() != 1 || a.size() != 3) {
    throw py::value_error(std::string(what) + ": expected 3 numbers (x, y, z)");
  }
  const auto c = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  return {c.at(0), c.at(1), c.at(2)};
}

Cell cell_from_values(py::handle values8, std::string_view value_name) {
  const py::array a = real_array(values8, "values8");
  const bool cube = a.ndim() == 3 && a.shape(0) == 2 && a.shape(1) == 2 && a.shape(2) == 2;
  if (!(a.ndim() == 1 && a.size() == 8) && !cube) {
    const std::string got = a.ndim() == 1
                                ? std::to_string(a.size())
                                : "an array of shape " + std::string(py::str(a.attr("shape")));
    throw py::value_error("expected 8 corner values, got " + got);
  }
  const auto c = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  Cell cell;
  for (int k = 0; k < 8; ++k) {
    cell.values[k] = c.data()[k];
    if (!std::isfinite(cell.values[k])) {
      throw py::value_error(std::string(value_name) + " " + std::to_string(k) +
                            ": must be finite, got '" +
                            std::string(py::str(py::float_(cell.values[k]))) + "'");
    }
  }
  return cell;
}

}  // namespace tptd::python
