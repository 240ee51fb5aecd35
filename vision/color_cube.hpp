// Fast path: the ColorTable's answer for every 24-bit RGB colour, compiled once into a
// 16 MiB cube of palette indices (one byte per colour) plus a palette of the distinct
// class masks. classify_image then costs one table load per pixel instead of the HSI
// arithmetic, and agrees with ColorTable bit for bit by construction (tested on every
// colour in tests/vision/color_cube_test.cpp).
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "vision/color_table.hpp"

namespace spotkick::vision {

class ColorCube {
 public:
  /// Classifies all 2^24 colours through TABLE (about a second, single thread). Throws
  /// InputError when the spec yields more than 256 distinct masks.
  explicit ColorCube(const ColorTable& table);

  std::uint32_t classify(std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
    return palette_[cube_[(static_cast<std::uint32_t>(r) << 16) | (g << 8) | b]];
  }
  /// Same output as ColorTable::classify_image: CV_32SC1 class masks of an 8-bit RGB image.
  void classify_image(const cv::Mat& rgb, cv::Mat& masks) const;
  size_t palette_size() const { return palette_.size(); }

 private:
  std::vector<std::uint8_t> cube_;       // palette index per RGB colour
  std::vector<std::uint32_t> palette_;   // distinct class masks
};

}  // namespace spotkick::vision
