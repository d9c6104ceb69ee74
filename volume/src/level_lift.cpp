#include "level_lift.h"

#include <algorithm>
#include <cmath>

namespace tptd::volume {

double max_abs_sample(const Volume& volume) {
  return volume.values.visit([](auto samples) {
    double scale = 0;
    for (const auto v : samples) scale = std::max(scale, std::abs(double(v)));
    return scale;
  });
}

LevelLift::LevelLift(double magnitude, double alpha, double beta) {
  for (double l : {alpha, beta})
    if (std::isfinite(l)) level_[levels_++] = l;
  if (levels_ == 0) return;
  const double scale = magnitude;
  for (int l = 0; l < levels_; ++l) {
    const double level = level_[l];
    const double size = std::max(scale, std::abs(level));
    double delta = std::ldexp(size, -20);
    // The two levels of an interval: nothing lifted or lowered may cross the other one.
    if (levels_ == 2) delta = std::min(delta, (level_[1] - level_[0]) / 4);
    window_[l] = std::min(std::ldexp(size, -kWindowBits), delta / 2);
    up_[l] = level + delta;
    down_[l] = level - delta;
    if (!(up_[l] > level) || !std::isfinite(up_[l])) up_[l] = std::nextafter(level, INFINITY);
    if (!(down_[l] < level) || !std::isfinite(down_[l]))
      down_[l] = std::nextafter(level, -INFINITY);
    if (!std::isfinite(up_[l])) up_[l] = level;  // the largest double: nothing above it
    if (!std::isfinite(down_[l])) down_[l] = level;
  }
  // Adjacent doubles alpha < beta: nothing lies between them; no lift.
  if (levels_ == 2 && !(up_[0] < level_[1] && down_[1] > level_[0])) {
    up_[0] = level_[0];
    down_[1] = level_[1];
  }
}

bool interval_narrower_than_doubles_resolve(double magnitude, double alpha, double beta) {
  if (!std::isfinite(alpha) || !std::isfinite(beta)) return false;
  const double size = std::max({magnitude, std::abs(alpha), std::abs(beta)});
  return beta - alpha < std::ldexp(size, -LevelLift::kWindowBits);
}

}  // namespace tptd::volume
