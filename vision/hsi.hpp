// HSI quantisation of the paper's formula (1), exactly as DESIGN.md §5 fixes it.
#pragma once

#include <cstdint>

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

}  // namespace spotkick::vision
