// libFuzzer harness: tptd::io::read_tri_mesh / read_tet_mesh on arbitrary bytes. The first byte
// picks the reader: (byte % 12) 0..7 a surface from .ply .obj .stl .vtk .vtu .vtp .msh .mesh,
// 8..11 a tetrahedral mesh from .vtu .vtk .msh .mesh; the rest is the file (staged as in
// reader_harness.h). Seeds: libfuzzer/corpus/fuzz_read_mesh/ (libfuzzer/make_mesh_corpus.py).
//
// Crash criterion: a mesh whose indices are all in range, coordinates finite, cells not empty and
// value arrays of the right length, or an InputError; anything else aborts (__builtin_trap).
#include <unistd.h>

#include "reader_harness.h"
#include "tptd/io/read_mesh.h"

namespace {

const char* const kNames[12] = {"mesh.ply", "mesh.obj", "mesh.stl", "mesh.vtk",
                                "mesh.vtu", "mesh.vtp", "mesh.msh", "mesh.mesh",
                                "mesh.vtu", "mesh.vtk", "mesh.msh", "mesh.mesh"};

template <typename Mesh>
void check_common(const Mesh& m) {
  for (const auto& p : m.points)
    for (double c : p)
      if (!std::isfinite(c)) __builtin_trap();
  if (!m.point_values.empty() && m.point_values.size() != m.points.size()) __builtin_trap();
}

void check(const tptd::TriMesh& m) {
  check_common(m);
  if (m.triangles.empty()) __builtin_trap();
  for (const auto& t : m.triangles)
    for (auto v : t)
      if (v >= m.points.size()) __builtin_trap();
}

void check(const tptd::TetMesh& m) {
  check_common(m);
  if (m.tets.empty() || (!m.tet_case.empty() && m.tet_case.size() != m.tets.size()))
    __builtin_trap();
  for (const auto& t : m.tets)
    for (auto v : t)
      if (v >= m.points.size()) __builtin_trap();
}

void remove_staged() {
  for (const char* name : kNames) ::unlink((tptd_fuzz::temp_dir() + "/" + name).c_str());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const bool registered = [] {
    tptd_fuzz::temp_dir();  // its removal is registered first, so it runs after ours
    std::atexit(remove_staged);
    return true;
  }();
  (void)registered;
  const int pick = data[0] % 12;
  const std::string path = tptd_fuzz::stage(data + 1, size - 1, kNames[pick]);
  try {
    if (pick < 8)
      check(tptd::io::read_tri_mesh(path));
    else
      check(tptd::io::read_tet_mesh(path));
  } catch (const tptd::io::InputError&) {
    // the documented rejection
  } catch (...) {
    __builtin_trap();
  }
  return 0;
}
