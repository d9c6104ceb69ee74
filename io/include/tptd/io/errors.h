#pragma once
// The two exceptions of the file layer. Both carry a one-line message "<path>: <problem>" that the
// CLI prints as is (and exits with status 2).
// Start here: catch InputError around the readers, OutputError around the writers.
#include <stdexcept>

namespace tptd::io {

// A volume (or mesh) file that cannot be read: missing, truncated, malformed, unsupported,
// too large, or containing NaN/Inf samples.
class InputError : public std::runtime_error {
  using runtime_error::runtime_error;
};

// An output that cannot be written: unwritable directory, disk full, failed rename, unknown
// extension. When it is thrown nothing is left behind (no partial file, no temporary file).
class OutputError : public std::runtime_error {
  using runtime_error::runtime_error;
};

}  // namespace tptd::io
