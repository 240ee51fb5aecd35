#include "vision/hsi.hpp"

#include <algorithm>
#include <cmath>

namespace spotkick::vision {

namespace {

// The three quantisers of docs/design.md (Vision, HSI quantisation), shared by quantize_hsi and
// HsiLut so that both evaluate the very same double expressions.
int intensity8(double R, double G, double B) {
  const double I = (R + G + B) / 3.0;
  return static_cast<int>(std::clamp(std::floor(I + 0.5), 0.0, 255.0));
}

int saturation8(double R, double G, double B) {
  const double I = (R + G + B) / 3.0;
  const double S = I == 0.0 ? 0.0 : 1.0 - std::min({R, G, B}) / I;
  return std::clamp(static_cast<int>(std::floor(255.0 * S + 0.5)), 0, 255);
}

int hue8(double R, double G, double B) {
  double H = std::atan2(std::sqrt(3.0) * (G - B), 2.0 * R - G - B);  // atan2(0, 0) = 0
  if (H < 0.0) H += 2.0 * M_PI;
  return static_cast<int>(std::floor(H * 256.0 / (2.0 * M_PI))) & 255;  // mod 256
}

}  // namespace

// The quantisation of docs/design.md (HSI quantisation), evaluated in double exactly as written
// there.
Hsi8 quantize_hsi(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const double R = r, G = g, B = b;
  Hsi8 out;
  out.h = static_cast<std::uint8_t>(hue8(R, G, B));
  out.s = static_cast<std::uint8_t>(saturation8(R, G, B));
  out.i = static_cast<std::uint8_t>(intensity8(R, G, B));
  return out;
}

// Formula (2): saturation must exceed a threshold that falls with intensity.
bool is_chromatic(const Hsi8& hsi, double a) {
  return static_cast<double>(hsi.s) > 255.0 - a * static_cast<double>(hsi.i);
}

const HsiLut& HsiLut::instance() {
  static const HsiLut lut;  // thread-safe initialisation (C++11)
  return lut;
}

// Each entry from a representative colour with the same arguments: hue from (R-B, G-B)
// with B = 0 (2R-G-B and G-B are the same exact integers), saturation and intensity from
// a colour with the given sum and minimum (they depend on nothing else).
HsiLut::HsiLut() : hue_(511 * 511), sat_(256 * kSums, 0), int_(kSums) {
  for (int drb = -255; drb <= 255; ++drb)
    for (int dgb = -255; dgb <= 255; ++dgb)
      hue_[(drb + 255) * 511 + (dgb + 255)] = static_cast<std::uint8_t>(hue8(drb, dgb, 0));
  for (int sum = 0; sum < kSums; ++sum) {
    int_[sum] = static_cast<std::uint8_t>(intensity8(sum, 0, 0));
    for (int mn = 0; mn <= 255 && 3 * mn <= sum; ++mn) {
      // Any colour with this min and sum: min, then the rest split under 255 each.
      const int rest = sum - mn, g = std::min(255, rest - mn), b = rest - g;
      sat_[mn * kSums + sum] = static_cast<std::uint8_t>(saturation8(mn, g, b));
    }
  }
}

std::string HsiLut::fingerprint() const {
  std::string out(hue_.begin(), hue_.end());
  out.append(sat_.begin(), sat_.end());
  out.append(int_.begin(), int_.end());
  return out;
}

}  // namespace spotkick::vision
