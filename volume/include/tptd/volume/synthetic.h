#pragma once
// Built-in volumes generated in code, chosen by name, so that runs and benchmarks need no file.
//   sphere          signed distance to a sphere of radius 0.6 in [-1,1]^3 (negative inside)
//   dumbbell        signed distance to two balls joined by a thin rod, plus a thin ring: thin
//                   parts like the paper's knee SDF; [-1,1]^3, negative inside
//   marschner-lobb  the Marschner-Lobb test function (f_M = 6, alpha = 0.25) on [-1,1]^3
//   tangle          x^4 - 5x^2 + y^4 - 5y^2 + z^4 - 5z^2 + 11.8 on [-3,3]^3
//   random          seeded uniform values in [0, 1) at every sample: rich in saddles
// Each has a default interval for the README's run and the benchmarks.
// Start here: make_synthetic(name, n); synthetic_volumes() lists the names.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "tptd/layer_source.h"
#include "tptd/volume.h"

namespace tptd::volume {

struct SyntheticInfo {
  std::string_view name;
  std::string_view description;
  double alpha, beta;        // a default interval
  std::size_t default_size;  // samples per axis
};

// @return  the five volumes above, in that order (static storage)
const std::vector<SyntheticInfo>& synthetic_volumes();
// @param[in] name  exact, e.g. "marschner-lobb"
// @return  its entry in synthetic_volumes(), or nullptr for an unknown name
const SyntheticInfo* find_synthetic(std::string_view name);

// @param[in] name  a name from synthetic_volumes()
// @param[in] n     samples per axis, 2..2048
// @param[in] seed  used by "random" only; the same seed gives the same values
// @return  n x n x n samples, the first and last on the box's faces (tangle [-3,3]^3, the
//          others [-1,1]^3)
// @throws std::invalid_argument  for an unknown name or n outside 2..2048
Volume make_synthetic(std::string_view name, std::size_t n, std::uint64_t seed = 1);

// The same volume, computed layer by layer as the streaming sweep asks for it (stream_mesh.h):
// identical samples, none held.
// @throws std::invalid_argument  as make_synthetic
std::unique_ptr<LayerSource> synthetic_layers(std::string_view name, std::size_t n,
                                              std::uint64_t seed = 1);

}  // namespace tptd::volume
