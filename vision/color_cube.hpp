// Fast path: the ColorTable's answer for every 24-bit RGB colour, compiled once into a
// 16 MiB cube of palette indices (one byte per colour) plus a palette of the distinct
// class masks. Classifying a pixel is then one table load instead of the HSI arithmetic,
// and agrees with ColorTable bit for bit by construction (tested on every colour in
// tests/vision/color_cube_test.cpp). segment_row goes straight from RGB to the run-length
// rows that SeedFill consumes, so the fast path never builds a 32-bit mask image.
//
// Immutable after construction: share one cube between threads (Pipeline holds it through
// a shared_ptr to const).
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "vision/color_table.hpp"
#include "vision/seed_fill.hpp"

namespace spotkick::vision {

class ColorCube {
 public:
  /// Classifies all 2^24 colours through TABLE (HsiLut lookups: tens of milliseconds, split
  /// over up to 4 threads; the cube is the same for any thread count).
  /// Throws InputError when the spec yields more than 256 distinct masks.
  /// THREADS 0: the core count, at most 4.
  explicit ColorCube(const ColorTable& table, unsigned threads = 0);

  std::uint32_t classify(std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
    return palette_[index(r, g, b)];
  }
  /// Palette index of a colour; palette()[index] is its class mask.
  std::uint8_t index(std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
    return cube_[(static_cast<std::uint32_t>(r) << 16) | (static_cast<std::uint32_t>(g) << 8) | b];
  }
  /// Same output as ColorTable::classify_image: CV_32SC1 class masks of an 8-bit RGB image.
  void classify_image(const cv::Mat& rgb, cv::Mat& masks) const;
  /// One row of WIDTH RGB pixels into SEGMENTS (runs of equal masks, cleared first) and,
  /// when INDEX_ROW is not null, each pixel's palette index.
  void segment_row(const std::uint8_t* rgb, int width, std::vector<MaskSegment>& segments,
                   std::uint8_t* index_row) const;

  const std::vector<std::uint32_t>& palette() const { return palette_; }
  size_t palette_size() const { return palette_.size(); }

 private:
  std::unique_ptr<std::uint8_t[]> cube_;  // palette index per RGB colour (2^24, not zeroed first)
  std::vector<std::uint32_t> palette_;    // distinct class masks
};

/// Regions of an 8-bit RGB image through CUBE: the same list as
/// seed_fill(ColorTable masks, SPEC) for the table the cube was built from. INDEX, when
/// not null, receives the CV_8UC1 palette-index image (for per-pixel queries afterwards).
std::vector<Region> seed_fill_fast(const cv::Mat& rgb, const ColorCube& cube, const ColorSpec& spec,
                                   cv::Mat* index = nullptr);

}  // namespace spotkick::vision
