#include "vision/hsi.hpp"

#include <algorithm>
#include <cmath>

namespace spotkick::vision {

// DESIGN.md §5 quantisation, evaluated in double exactly as written there.
Hsi8 quantize_hsi(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const double R = r, G = g, B = b;
  const double I = (R + G + B) / 3.0;
  const double i_rounded = std::floor(I + 0.5);
  const int i8 = static_cast<int>(std::clamp(i_rounded, 0.0, 255.0));

  const double S = I == 0.0 ? 0.0 : 1.0 - std::min({R, G, B}) / I;
  const int s8 = std::clamp(static_cast<int>(std::floor(255.0 * S + 0.5)), 0, 255);

  double H = std::atan2(std::sqrt(3.0) * (G - B), 2.0 * R - G - B);  // atan2(0, 0) = 0
  if (H < 0.0) H += 2.0 * M_PI;
  const int h8 = static_cast<int>(std::floor(H * 256.0 / (2.0 * M_PI))) & 255;  // mod 256

  Hsi8 out;
  out.h = static_cast<std::uint8_t>(h8);
  out.s = static_cast<std::uint8_t>(s8);
  out.i = static_cast<std::uint8_t>(i8);
  return out;
}

// Formula (2): saturation must exceed a threshold that falls with intensity.
bool is_chromatic(const Hsi8& hsi, double a) {
  return static_cast<double>(hsi.s) > 255.0 - a * static_cast<double>(hsi.i);
}

}  // namespace spotkick::vision
