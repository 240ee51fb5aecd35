// Small numeric helpers used across modules, defined once.
#pragma once

#include <algorithm>
#include <cmath>

namespace spotkick {

/// A in (-pi, pi] (std::remainder: exact, no drift for large angles).
inline double wrap_angle(double a) { return std::remainder(a, 2.0 * M_PI); }

/// Cosine ease over S in [0, 1] (clamped): 0 -> 0, 1 -> 1, zero velocity at both ends. Every
/// interpolated motion in spotkick (swing foot, keyframes, kick keys) uses this one curve.
inline double cosine_ease(double s) { return 0.5 - 0.5 * std::cos(M_PI * std::clamp(s, 0.0, 1.0)); }

}  // namespace spotkick
