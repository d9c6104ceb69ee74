#pragma once
// Writing a Volume (e.g. a synthetic field, to look at it in ParaView or feed another tool the
// same samples). Atomic and deterministic like the mesh writers; OutputError on failure.
// Start here: write_volume(path, volume).
#include <string>

#include "tptd/io/errors.h"
#include "tptd/volume.h"

namespace tptd::io {

// By extension: .vti (VTK XML ImageData, Float64 point data "value", appended raw) or .nrrd
// (NRRD0004, type double, raw, little endian, spacings and space origin). Values are written as
// float64, so read_volume gives back exactly the same Volume.
// @param[in] path    ends in .vti or .nrrd (case-insensitive), else OutputError
// @param[in] volume  dims all > 0 and values.size() == nx*ny*nz, else OutputError
// @throws OutputError  as above, or when the file cannot be written
void write_volume(const std::string& path, const Volume& volume);

}  // namespace tptd::io
