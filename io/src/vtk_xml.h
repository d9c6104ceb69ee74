#pragma once
// VTK XML files (.vti, .vtu): the file-level settings, the dataset element, and every DataArray
// with the section it is in; decoding of one array to doubles (ascii, inline base64, appended raw
// or base64; UInt32/UInt64 headers; optional zlib).
#include <optional>
#include <string>
#include <vector>

#include "tptd/samples.h"
#include "xml_scan.h"

namespace tptd::io::detail {

struct VtkArray {
  Tag tag;
  std::string section;             // "PointData", "CellData", "Points", "Cells", or "" (elsewhere)
  std::size_t begin = 0, end = 0;  // inline content
};

struct VtkXml {
  std::string path;
  std::string file;
  std::string type;     // VTKFile type
  std::string version;  // VTKFile version ("" if absent)
  bool big_endian = false;
  std::size_t header_size = 4;
  bool zlib = false;
  std::optional<Tag> dataset;  // <ImageData>, <UnstructuredGrid>, ...
  std::vector<Tag> pieces;
  std::string point_scalars, cell_scalars;  // Scalars attributes
  std::vector<VtkArray> arrays;
  std::optional<Tag> appended;
  std::size_t appended_start = 0;

  // The array named `name` in `section`, or nullptr.
  const VtkArray* find(const std::string& section, const std::string& name) const;
};

// Reads and scans the file; checks that VTKFile's type is `expected_type`.
VtkXml scan_vtk_xml(const std::string& path, const char* expected_type);

// `count` values (count = tuples * components, checked against NumberOfComponents = `components`)
// of the array, as doubles; integer types up to 64 bits (64-bit values must be < 2^53 in
// magnitude). NaN/Inf are errors. `what` names the array in messages.
std::vector<double> decode_vtk_array(const VtkXml& xml, const VtkArray& array, std::size_t count,
                                     std::size_t components, const std::string& what);
// decode_vtk_array keeping a binary array's stored type (ascii and 64-bit integers: float64).
Samples decode_vtk_samples(const VtkXml& xml, const VtkArray& array, std::size_t count,
                           std::size_t components, const std::string& what);

// Bytes per value of a DataArray type ("Float32": 4, ...); 0 for an unknown type.
std::size_t vtk_type_size(const std::string& type);

// Whitespace-separated numbers of an attribute, exactly `count` of them.
std::vector<double> vtk_numbers(const std::string& text, std::size_t count, const std::string& path,
                                const char* what);

}  // namespace tptd::io::detail
