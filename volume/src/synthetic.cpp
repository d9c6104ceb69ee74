#include "tptd/volume/synthetic.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tptd::volume {
namespace {

double length(double x, double y, double z) {
  return std::sqrt(x * x + y * y + z * z);
}

double sd_sphere(double x, double y, double z) {
  return length(x, y, z) - 0.6;
}

// Two balls joined by a thin rod, and a thin ring around the rod: union of distance fields.
double sd_dumbbell(double x, double y, double z) {
  const double ball0 = length(x + 0.55, y, z) - 0.3;
  const double ball1 = length(x - 0.55, y, z) - 0.3;
  const double cx = std::clamp(x, -0.55, 0.55);
  const double rod = length(x - cx, y, z) - 0.05;
  const double ring = length(length(y, z, 0) - 0.45, x, 0) - 0.04;
  return std::min(std::min(ball0, ball1), std::min(rod, ring));
}

double marschner_lobb(double x, double y, double z) {
  constexpr double fm = 6, a = 0.25, pi = std::numbers::pi;
  const double r = std::sqrt(x * x + y * y);
  const double rho = std::cos(2 * pi * fm * std::cos(pi * r / 2));
  return (1 - std::sin(pi * z / 2) + a * (1 + rho)) / (2 * (1 + a));
}

double tangle(double x, double y, double z) {
  return x * x * x * x - 5 * x * x + y * y * y * y - 5 * y * y + z * z * z * z - 5 * z * z + 11.8;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

const std::vector<SyntheticInfo>& synthetic_volumes() {
  static const std::vector<SyntheticInfo> list = {
      {"sphere", "signed distance to a sphere of radius 0.6, [-1,1]^3", -INFINITY, 0.0, 32},
      {"dumbbell", "signed distance to two balls, a thin rod and a thin ring, [-1,1]^3", -0.15,
       -0.01, 64},
      {"marschner-lobb", "Marschner-Lobb function (f_M = 6, alpha = 0.25), [-1,1]^3", 0.45, 0.55,
       41},
      {"tangle", "tangle cube x^4-5x^2+y^4-5y^2+z^4-5z^2+11.8, [-3,3]^3", -0.5, 0.5, 48},
      {"random", "seeded uniform random values in [0,1)", 0.45, 0.55, 32},
  };
  return list;
}

const SyntheticInfo* find_synthetic(std::string_view name) {
  for (const auto& s : synthetic_volumes())
    if (s.name == name) return &s;
  return nullptr;
}

namespace {

void check_synthetic(std::string_view name, std::size_t n) {
  if (!find_synthetic(name))
    throw std::invalid_argument("unknown synthetic volume '" + std::string(name) + "'");
  if (n < 2 || n > 2048) throw std::invalid_argument("synthetic volume size must be in 2..2048");
}

VolumeGrid synthetic_grid(std::string_view name, std::size_t n) {
  VolumeGrid g;
  g.dims = {n, n, n};
  const double half = name == "tangle" ? 3.0 : 1.0;
  const double h = 2 * half / double(n - 1);
  g.spacing = {h, h, h};
  g.origin = {-half, -half, -half};
  return g;
}

// Layers [k0, k0 + count) of the volume into out, x fastest.
void fill_layers(std::string_view name, const VolumeGrid& g, std::uint64_t seed, std::size_t k0,
                 std::size_t count, double* out) {
  double (*field)(double, double, double) = name == "sphere"           ? sd_sphere
                                            : name == "dumbbell"       ? sd_dumbbell
                                            : name == "marschner-lobb" ? marschner_lobb
                                            : name == "tangle"         ? tangle
                                                                       : nullptr;
  const std::size_t n = g.dims[0];
  const double lo = g.origin[0], h = g.spacing[0];
  for (std::size_t k = k0; k < k0 + count; ++k)
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < n; ++i) {
        const double x = lo + h * double(i), y = lo + h * double(j), z = lo + h * double(k);
        const std::size_t idx = i + n * (j + n * k);
        *out++ = field ? field(x, y, z)
                       : double(splitmix64(seed * 0x100000001B3ull + idx) >> 11) * 0x1.0p-53;
      }
}

class SyntheticLayers final : public LayerSource {
 public:
  SyntheticLayers(std::string_view name, std::size_t n, std::uint64_t seed)
      : name_(name), seed_(seed) {
    grid_ = synthetic_grid(name, n);
  }
  void read_layers(std::size_t k0, std::size_t count, double* out) override {
    if (k0 + count > grid_.dims[2]) throw std::out_of_range("read_layers: past the last layer");
    fill_layers(name_, grid_, seed_, k0, count, out);
  }
  std::size_t stored_sample_bytes() const override { return 0; }  // computed, not stored

 private:
  std::string name_;
  std::uint64_t seed_;
};

}  // namespace

Volume make_synthetic(std::string_view name, std::size_t n, std::uint64_t seed) {
  check_synthetic(name, n);
  const VolumeGrid g = synthetic_grid(name, n);
  Volume v;
  v.dims = g.dims;
  v.spacing = g.spacing;
  v.origin = g.origin;
  std::vector<double> values(n * n * n);
  fill_layers(name, g, seed, 0, n, values.data());
  v.values = std::move(values);
  return v;
}

std::unique_ptr<LayerSource> synthetic_layers(std::string_view name, std::size_t n,
                                              std::uint64_t seed) {
  check_synthetic(name, n);
  return std::make_unique<SyntheticLayers>(name, n, seed);
}

}  // namespace tptd::volume
