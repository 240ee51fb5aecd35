// The paper's improved look-up table (section 2.1): three 256-entry arrays of 32-bit masks,
// bit j = class j's strict box, bit j+16 = its loose box. A pixel's classes are
// HClass[h8] & SClass[s8] & IClass[i8], masked to the chromatic or the achromatic classes
// by formula (2). HSI comes from HsiLut (bit for bit quantize_hsi) and formula (2) from a
// per-intensity integer threshold, so classify is a handful of table loads.
#pragma once

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>

#include "vision/color_spec.hpp"
#include "vision/hsi.hpp"

namespace spotkick::vision {

constexpr std::uint32_t strict_bit(int class_index) { return 1u << class_index; }
constexpr std::uint32_t loose_bit(int class_index) { return 1u << (class_index + 16); }

class ColorTable {
 public:
  explicit ColorTable(const ColorSpec& spec);

  /// Class mask of one pixel through the three tables.
  std::uint32_t classify(std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
    return classify(lut_.quantize(r, g, b));
  }
  /// Class mask of one quantised pixel.
  std::uint32_t classify(const Hsi8& q) const {
    const std::uint32_t m = h_class_[q.h] & s_class_[q.s] & i_class_[q.i];
    return m & (q.s > chroma_threshold_[q.i] ? chromatic_bits_ : achromatic_bits_);
  }
  /// Class mask of every pixel of an 8-bit RGB image into a CV_32SC1 image.
  void classify_image(const cv::Mat& rgb, cv::Mat& masks) const;

  const std::array<std::uint32_t, 256>& h_class() const { return h_class_; }
  const std::array<std::uint32_t, 256>& s_class() const { return s_class_; }
  const std::array<std::uint32_t, 256>& i_class() const { return i_class_; }
  /// Every table and bit mask that classify reads, as bytes: two tables classify alike
  /// exactly when their fingerprints (and HsiLut's) are equal. Keys the ColorCube cache.
  std::string fingerprint() const;

 private:
  const HsiLut& lut_ = HsiLut::instance();
  /// Formula (2) as integers: s8 > 255 - a*i8 exactly when s8 > floor(255 - a*i8).
  std::array<int, 256> chroma_threshold_{};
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
