// The paper's improved look-up table (section 2.1): three 256-entry arrays of 32-bit masks,
// bit j = class j's strict box, bit j+16 = its loose box. A pixel's classes are
// HClass[h8] & SClass[s8] & IClass[i8], masked to the chromatic or the achromatic classes
// by formula (2).
#pragma once

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>

#include "vision/color_spec.hpp"

namespace spotkick::vision {

constexpr std::uint32_t strict_bit(int class_index) { return 1u << class_index; }
constexpr std::uint32_t loose_bit(int class_index) { return 1u << (class_index + 16); }

class ColorTable {
 public:
  explicit ColorTable(const ColorSpec& spec);

  /// Class mask of one pixel through the three tables.
  std::uint32_t classify(std::uint8_t r, std::uint8_t g, std::uint8_t b) const;
  /// Class mask of every pixel of an 8-bit RGB image into a CV_32SC1 image.
  void classify_image(const cv::Mat& rgb, cv::Mat& masks) const;

  const std::array<std::uint32_t, 256>& h_class() const { return h_class_; }
  const std::array<std::uint32_t, 256>& s_class() const { return s_class_; }
  const std::array<std::uint32_t, 256>& i_class() const { return i_class_; }

 private:
  double a_;
  std::uint32_t chromatic_bits_ = 0;
  std::uint32_t achromatic_bits_ = 0;
  std::array<std::uint32_t, 256> h_class_{};
  std::array<std::uint32_t, 256> s_class_{};
  std::array<std::uint32_t, 256> i_class_{};
};

/// Reference classifier: compares the pixel against every box (no tables).
std::uint32_t classify_brute_force(const ColorSpec& spec, std::uint8_t r, std::uint8_t g,
                                   std::uint8_t b);

}  // namespace spotkick::vision
