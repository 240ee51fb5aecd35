// HSI quantisation of the paper's formula (1), exactly as docs/design.md (HSI quantisation) states
// it: the reference function quantize_hsi, and HsiLut, the same numbers from tables.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace spotkick::vision {

/// Quantised hue (1/256 turns), saturation (0..255) and intensity (0..255).
struct Hsi8 {
  std::uint8_t h = 0;
  std::uint8_t s = 0;
  std::uint8_t i = 0;
};

/// Exact quantisation of one 8-bit RGB pixel (double precision arithmetic).
Hsi8 quantize_hsi(std::uint8_t r, std::uint8_t g, std::uint8_t b);

/// Formula (2) on quantised values: chromatic when s8 > 255 - a * i8.
bool is_chromatic(const Hsi8& hsi, double a);

/// quantize_hsi through tables, bit for bit (tests/vision/hsi_test.cpp checks all 2^24
/// colours). The formulas factor exactly: h8 depends only on (R-B, G-B) (both atan2
/// arguments are exact small integers in double), s8 only on (min, R+G+B), i8 only on
/// R+G+B; each table entry is quantize_hsi's own expression evaluated once. About 450 KiB,
/// immutable, one instance per process (instance()).
class HsiLut {
 public:
  static const HsiLut& instance();

  /// The three tables as bytes (keys the ColorCube cache together with ColorTable's).
  std::string fingerprint() const;

  Hsi8 quantize(std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
    const int sum = r + g + b;
    const int mn = r < g ? (r < b ? r : b) : (g < b ? g : b);
    Hsi8 q;
    q.h = hue_[(r - b + 255) * 511 + (g - b + 255)];
    q.s = sat_[mn * kSums + sum];
    q.i = int_[sum];
    return q;
  }

 private:
  HsiLut();
  static constexpr int kSums = 766;  // R+G+B = 0..765
  std::vector<std::uint8_t> hue_;    // [(R-B+255) * 511 + (G-B+255)]
  std::vector<std::uint8_t> sat_;    // [min * 766 + sum]
  std::vector<std::uint8_t> int_;    // [sum]
};

}  // namespace spotkick::vision
