// Fast path: the ColorTable's answer for every 24-bit RGB colour, compiled once into a
// 16 MiB cube of palette indices (one byte per colour) plus a palette of the distinct
// class masks. Classifying a pixel is then one table load instead of the HSI arithmetic,
// and agrees with ColorTable bit for bit by construction (tested on every colour in
// tests/vision/color_cube_test.cpp). segment_row goes straight from RGB to the run-length
// rows that SeedFill consumes, so the fast path never builds a 32-bit mask image.
//
// Immutable after construction: share one cube between threads (Pipeline holds it through
// a shared_ptr to const). Building takes tens of milliseconds, so processes keep the cube
// in a cache folder (ColorCube::cached, color_cube_cache.cpp) named by a digest of every
// table the classification reads; a later process maps the file instead of building.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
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

  /// The cube of TABLE mapped from CACHE_DIR when a valid file for it is there (a few ms),
  /// else built and saved there (atomically: written aside, then renamed) for the next
  /// process. CACHE_DIR empty: built, no cache. The cache never makes this fail: a
  /// missing, truncated or corrupt file is rebuilt and an unwritable folder only means the
  /// next process builds too. Throws InputError as the constructor does.
  static std::shared_ptr<const ColorCube> cached(const ColorTable& table,
                                                 const std::string& cache_dir);
  /// The cache folder: $SPOTKICK_CACHE_DIR when set ("" or "off": no cache), else
  /// $XDG_CACHE_HOME/spotkick, else $HOME/.cache/spotkick, else none.
  static std::string default_cache_dir();
  /// 64 hex digits naming TABLE's cube: SHA-256 of the file format version and the
  /// fingerprints of TABLE and HsiLut.
  static std::string cache_key(const ColorTable& table);
  /// True when this cube was mapped from a cache file rather than built.
  bool from_cache() const { return from_cache_; }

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
  ColorCube() = default;  // for cached(): fields set there

  std::shared_ptr<const void> storage_;  // owns cube_: a heap buffer or a file mapping
  const std::uint8_t* cube_ = nullptr;   // palette index per RGB colour (2^24)
  std::vector<std::uint32_t> palette_;   // distinct class masks
  bool from_cache_ = false;
};

/// Regions of an 8-bit RGB image through CUBE: the same list as
/// seed_fill(ColorTable masks, SPEC) for the table the cube was built from. INDEX, when
/// not null, receives the CV_8UC1 palette-index image (for per-pixel queries afterwards).
std::vector<Region> seed_fill_fast(const cv::Mat& rgb, const ColorCube& cube, const ColorSpec& spec,
                                   cv::Mat* index = nullptr);

}  // namespace spotkick::vision
