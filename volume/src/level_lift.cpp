#include "level_lift.h"

#include <algorithm>
#include <cmath>

namespace tptd::volume {

LevelLift::LevelLift(const Volume& volume, double alpha, double beta) : volume_(volume) {
  for (double l : {alpha, beta})
    if (std::isfinite(l)) level_[levels_++] = l;
}

void LevelLift::compute() {
  double scale = 0;
  for (double v : volume_.values) scale = std::max(scale, std::abs(v));
  for (int l = 0; l < levels_; ++l) {
    const double level = level_[l];
    double delta = std::ldexp(std::max(scale, std::abs(level)), -20);
    // A lifted lower level must stay below the upper one (both are levels of one interval).
    if (l + 1 < levels_) delta = std::min(delta, (level_[l + 1] - level) / 4);
    double up = level + delta;
    if (!(up > level) || !std::isfinite(up)) up = std::nextafter(level, INFINITY);
    if (!std::isfinite(up)) up = level;  // level is the largest double: nothing above it
    if (l + 1 < levels_ && !(up < level_[l + 1])) up = level;  // adjacent doubles: nothing between
    lifted_[l] = up;
  }
  ready_ = true;
}

}  // namespace tptd::volume
