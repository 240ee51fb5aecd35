// The colour of the light: a lamp of colour temperature T as an RGB gain, 1 at 6500 K (a
// linear fit to black-body white points between 3000 K and 10000 K; good enough to shift
// hues the way real lamps do). The renderer tints the scene with it; the camera's auto white
// balance searches along it, as real ones search along the black-body locus.
#pragma once

#include <algorithm>
#include <opencv2/core.hpp>

namespace spotkick::sim {

inline cv::Vec3d illuminant_rgb(double kelvin) {
  const double dt = kelvin - 6500.0;
  const cv::Vec3d t = dt < 0 ? cv::Vec3d(1.0, 1.0 + 0.00006 * dt, 1.0 + 0.00014 * dt)
                             : cv::Vec3d(1.0 - 0.00004 * dt, 1.0 - 0.00002 * dt, 1.0);
  return cv::Vec3d(std::max(t[0], 0.1), std::max(t[1], 0.1), std::max(t[2], 0.1));
}

}  // namespace spotkick::sim
