// read_volume(path, **raw_options): every volume format the CLI reads, as a numpy array a[z, y, x].
#include <string>

#include "array_volume.h"
#include "bindings.h"
#include "tptd/io/read_volume.h"

namespace tptd::python {
namespace {

io::SampleType sample_type(py::handle type) {
  // A name ("int16") or anything numpy takes as a dtype (numpy.int16, numpy.dtype("<i2"); the
  // byte order is big_endian's).
  std::string name;
  if (py::isinstance<py::str>(type)) {
    name = py::str(type);
  } else {
    const auto dtype = py::dtype::from_args(py::reinterpret_borrow<py::object>(type));
    name = py::str(dtype.attr("name"));
  }
  io::SampleType t;
  if (!io::parse_sample_type(name, t))
    throw py::value_error("type: unknown sample type '" + name + "'");
  return t;
}

std::size_t count(py::handle obj, const char* what) {
  const py::object i = py::module_::import("operator").attr("index")(obj);
  const long long v = i.cast<long long>();
  if (v < 0) throw py::value_error(std::string(what) + ": expected a non-negative integer");
  return std::size_t(v);
}

io::RawOptions raw_options(const py::kwargs& kw) {
  for (auto [key, value] : kw) {
    const std::string k = py::str(key);
    if (k != "dims" && k != "type" && k != "big_endian" && k != "header_bytes" && k != "spacing" &&
        k != "origin")
      throw py::type_error("read_volume() got an unexpected keyword argument '" + k + "'");
  }
  if (!kw.contains("dims")) throw py::value_error("raw input needs dims=(NX, NY, NZ)");
  io::RawOptions o;
  for (auto [key, value] : kw) {
    const std::string k = py::str(key);
    if (k == "dims") {
      const py::sequence d = py::reinterpret_borrow<py::sequence>(value);
      if (!py::isinstance<py::sequence>(value) || py::len(d) != 3)
        throw py::value_error("dims: expected NX, NY, NZ");
      for (int a = 0; a < 3; ++a) o.dims[a] = count(d[a], "dims");
    } else if (k == "type") {
      o.type = sample_type(value);
    } else if (k == "big_endian") {
      o.big_endian = value.cast<bool>();
    } else if (k == "header_bytes") {
      o.header_bytes = count(value, "header_bytes");
    } else if (k == "spacing") {
      o.spacing = xyz_triple(value, "spacing");
    } else if (k == "origin") {
      o.origin = xyz_triple(value, "origin");
    }
  }
  return o;
}

py::tuple read_volume(py::handle path_like, const py::kwargs& kw) {
  const std::string path = py::str(py::module_::import("os").attr("fspath")(path_like));
  const bool raw = kw.size() > 0;
  const io::RawOptions o = raw ? raw_options(kw) : io::RawOptions{};
  Volume v;
  {
    py::gil_scoped_release unlocked;
    v = raw ? io::read_raw(path, o) : io::read_volume(path);
  }
  const py::tuple spacing = py::make_tuple(v.spacing[0], v.spacing[1], v.spacing[2]);
  const py::tuple origin = py::make_tuple(v.origin[0], v.origin[1], v.origin[2]);
  return py::make_tuple(array_from_volume(std::move(v)), spacing, origin);
}

}  // namespace

void bind_read_functions(py::module_& m) {
  m.def("read_volume", &read_volume, py::arg("path"), R"doc(
read_volume(path, **raw_options) -> (a, spacing, origin)

Reads a volume file as the CLI does: by extension .nii, .nii.gz (NIfTI-1), .nrrd, .nhdr (NRRD),
.mha, .mhd (MetaImage), .vti (VTK ImageData); any other file as raw samples when raw options
are given, as `tptd intervol FILE --dims ... --type ...`:

  dims=(nx, ny, nz)    samples per axis, x fastest in the file (required for raw)
  type="uint8"         uint8, int8, int16, uint16, int32, uint32, float32, float64 (or a numpy
                       dtype of one of these)
  big_endian=False, header_bytes=0, spacing=(1, 1, 1), origin=(0, 0, 0)

Returns
  a        float64 array of shape (nz, ny, nx), C order, indexed a[z, y, x] (the file's x-fastest
           order); values converted exactly
  spacing  (sx, sy, sz), x, y, z order
  origin   (ox, oy, oz), the position of a[0, 0, 0]
so that interval_volume(a, alpha, beta, spacing=spacing, origin=origin) gives the CLI's mesh of
the file. Raises OSError with the CLI's message ("<path>: <problem>") for a missing, malformed
or unsupported file, ValueError / TypeError for bad raw options.)doc");
}

}  // namespace tptd::python
