#pragma once
// Shared by the file-reader harnesses: the readers take a path, so each input is written to a
// file in a private temporary directory (under $TMPDIR, default /tmp; made once per process,
// removed at exit) and read back from there.
//
// Inputs that contain the separator "%%DATA%%\n" are split: the bytes before it become the
// header file, the bytes after it the detached data file "data.raw" next to it (NRRD
// "data file: data.raw", MetaImage "ElementDataFile = data.raw"). Without the separator no
// data.raw exists, so a detached reference is a missing file.
//
// Crash criterion: a reader may return a Volume or throw tptd::io::InputError (the documented
// error type, docs/file-formats.md). Any other exception escaping is a bug: the harness aborts
// (__builtin_trap). So do sanitizer reports, timeouts (-timeout) and allocations beyond
// -rss_limit_mb / -malloc_limit_mb (run.sh sets them).
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "tptd/io/errors.h"
#include "tptd/io/read_volume.h"

namespace tptd_fuzz {

inline const std::string& temp_dir() {
  static const std::string dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string templ = std::string(base && *base ? base : "/tmp") + "/tptd-fuzz-XXXXXX";
    if (!mkdtemp(templ.data())) {
      std::perror("mkdtemp");
      std::abort();
    }
    static std::string to_remove;
    to_remove = templ;
    std::atexit([] {
      for (const char* name :
           {"/input.nii", "/input.nrrd", "/input.mha", "/input.vti", "/data.raw"})
        ::unlink((to_remove + name).c_str());
      ::rmdir(to_remove.c_str());
    });
    return templ;
  }();
  return dir;
}

inline void write_file(const std::string& path, const char* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    std::perror(path.c_str());
    std::abort();
  }
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
}

// Writes the input (split at the separator, see above) and returns the header file's path.
inline std::string stage(const std::uint8_t* data, std::size_t size, const char* file_name) {
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  const std::string dir = temp_dir();
  const std::string header = dir + "/" + file_name, detached = dir + "/data.raw";
  constexpr std::string_view kSeparator = "%%DATA%%\n";
  const auto at = in.find(kSeparator);
  if (at == std::string_view::npos) {
    ::unlink(detached.c_str());
    write_file(header, in.data(), in.size());
  } else {
    write_file(header, in.data(), at);
    const auto rest = in.substr(at + kSeparator.size());
    write_file(detached, rest.data(), rest.size());
  }
  return header;
}

// What every reader must give back: a Volume whose sizes and values are consistent.
inline void check_volume(const tptd::Volume& v) {
  const std::size_t n = v.dims[0] * v.dims[1] * v.dims[2];
  if (v.dims[0] < 1 || v.dims[1] < 1 || v.dims[2] < 1 || v.values.size() != n) __builtin_trap();
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(v.spacing[a]) || !(v.spacing[a] > 0) || !std::isfinite(v.origin[a]))
      __builtin_trap();
  for (double x : v.values)
    if (!std::isfinite(x)) __builtin_trap();
}

template <typename Reader>
int run_reader(const std::uint8_t* data, std::size_t size, const char* file_name, Reader reader) {
  const std::string path = stage(data, size, file_name);
  try {
    check_volume(reader(path));
  } catch (const tptd::io::InputError&) {
    // the documented rejection
  } catch (...) {
    __builtin_trap();  // any other exception type is a bug
  }
  return 0;
}

}  // namespace tptd_fuzz
