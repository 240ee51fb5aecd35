// Floating-threshold seed fill (section 2.2): for each class, the regions are the
// 8-connected components of its loose mask that hold at least one strict pixel, found in
// one raster pass; each region is kept when lambda = N_Thl / N_Thh meets Table 1.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "vision/color_spec.hpp"

namespace spotkick::vision {

struct Region {
  int class_index = 0;
  int n_loose = 0;       ///< N_Thh, pixels
  int n_strict = 0;      ///< N_Thl, pixels
  double lambda = 0.0;   ///< n_strict / n_loose
  bool kept = false;     ///< lambda >= lambda_threshold(n_loose)
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< inclusive bounding box, px
  double cx = 0.0, cy = 0.0;           ///< centroid, px
  double mu20 = 0.0, mu02 = 0.0, mu11 = 0.0;  ///< central second moments / n_loose, px^2
  int first_x = 0, first_y = 0;        ///< first pixel in raster order
};

/// Regions of every class of SPEC in a CV_32SC1 class-mask image (ColorTable output),
/// in class order, then raster order of each region's first pixel.
std::vector<Region> seed_fill(const cv::Mat& masks, const ColorSpec& spec);

}  // namespace spotkick::vision
