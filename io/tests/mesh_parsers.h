#pragma once
// Independent, test-only parsers of the mesh files tptd writes (only the subset it writes).
// They fail the current test (ADD_FAILURE) and return what they have on anything unexpected.
#include <string>

#include "tptd/mesh.h"

namespace tptd::io::test {

TetMesh parse_vtu(const std::string& bytes);
TetMesh parse_msh41(const std::string& text);
TetMesh parse_msh22(const std::string& text);
TetMesh parse_medit(const std::string& text);
TriMesh parse_ply(const std::string& bytes);
TriMesh parse_obj(const std::string& text);

}  // namespace tptd::io::test
