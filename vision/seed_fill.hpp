// Floating-threshold seed fill (section 2.2): for each class, the regions are the
// 8-connected components of its loose mask that hold at least one strict pixel, found in
// one raster pass; each region is kept when lambda = N_Thl / N_Thh meets Table 1.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "vision/color_spec.hpp"

namespace spotkick::vision {

struct Region {
  int class_index = 0;
  int n_loose = 0;                            ///< N_Thh, pixels
  int n_strict = 0;                           ///< N_Thl, pixels
  double lambda = 0.0;                        ///< n_strict / n_loose
  bool kept = false;                          ///< lambda >= lambda_threshold(n_loose)
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;         ///< inclusive bounding box, px
  double cx = 0.0, cy = 0.0;                  ///< centroid, px
  double mu20 = 0.0, mu02 = 0.0, mu11 = 0.0;  ///< central second moments / n_loose, px^2
  int first_x = 0, first_y = 0;               ///< first pixel in raster order
};

/// Regions of every class of SPEC in a CV_32SC1 class-mask image (ColorTable output),
/// in class order, then raster order of each region's first pixel.
std::vector<Region> seed_fill(const cv::Mat& masks, const ColorSpec& spec);

/// Pixels [x, next segment's x) of one row share the class mask MASK.
struct MaskSegment {
  int x = 0;               ///< first pixel, px
  std::uint32_t mask = 0;  ///< ColorTable bits
};

/// The same seed fill fed row by row with run-length rows (the fast path builds them
/// straight from the image, without a mask image). seed_fill(masks) is this class fed
/// with each row's runs of equal masks, so both give identical regions.
class SeedFill {
 public:
  SeedFill(const ColorSpec& spec, int width);

  /// The next row (rows come in order from 0): segments in ascending x, the first at
  /// x = 0; neighbours may share a mask.
  void add_row(const MaskSegment* segments, size_t n);
  /// Regions of all rows added, as seed_fill returns them. Call once.
  std::vector<Region> finish();

 private:
  struct Run {
    int y = 0, xs = 0, xe = 0;  // inclusive
    int cls = 0;
    int strict = 0;
    int parent = 0;
  };
  // Per-class runs of the row above and the current row.
  struct ClassRows {
    std::vector<int> prev, cur;  // run indices, ascending x
    size_t next_prev = 0;        // first run of `prev` that may still touch a new run
    int loose_start = 0, strict_start = 0, strict_count = 0;
  };
  int find_root(int i);
  void unite(int a, int b);
  void close_run(int c, int xe);

  const ColorSpec& spec_;
  int width_ = 0;
  int y_ = 0;
  std::uint32_t class_bits_ = 0;
  std::vector<ClassRows> rows_;
  std::vector<Run> runs_;
};

}  // namespace spotkick::vision
