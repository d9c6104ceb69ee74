#pragma once
// numpy in: a 3-d array a[z, y, x] of any real dtype, order or strides becomes a tptd::Volume
// (x fastest), 8 corner values become a Cell; and a Volume's samples go back out as an array.
#include <array>
#include <string_view>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "tptd/cell.h"
#include "tptd/volume.h"

namespace tptd::python {

namespace py = pybind11;

// np.asarray(obj) when its dtype is bool, integer or floating point; TypeError naming `what`
// otherwise (complex, object, strings, ...).
py::array real_array(py::handle obj, std::string_view what);

// The samples of `a` (a[z, y, x]: a.shape = (nz, ny, nx)) converted to double, x fastest. Raises
// ValueError unless a.ndim == 3. Sizes, values and spacing are checked later by the volume
// functions (volume::check_volume), with the library's messages.
Volume volume_from_array(py::handle a, const std::array<double, 3>& spacing,
                         const std::array<double, 3>& origin);

// Shape (nz, ny, nx), C order, owning the volume's samples (no copy).
py::array_t<double> array_from_volume(Volume&& volume);

// Three numbers (x, y, z) from a sequence; ValueError naming `what` otherwise.
std::array<double, 3> xyz_triple(py::handle obj, std::string_view what);

// Eight corner values (shape (8,) in corner order k = x + 2y + 4z, or (2, 2, 2) indexed
// [z, y, x], which is the same order), each finite. ValueError with the CLI's messages: "expected
// 8 corner values, got N", "<name> k: must be finite, got 'nan'".
Cell cell_from_values(py::handle values8, std::string_view value_name);

// A std::vector moved into a numpy array that owns it (no copy); shape and strides in elements.
template <class T, class Vector>
py::array_t<T> array_owning(Vector&& data, std::vector<py::ssize_t> shape) {
  auto* owned = new Vector(std::move(data));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<Vector*>(p); });
  return py::array_t<T>(shape, reinterpret_cast<const T*>(owned->data()), free_when_done);
}

}  // namespace tptd::python
