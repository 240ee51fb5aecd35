// Colour calibration, the paper's practice made a program: the strict and loose boxes of every
// class (and formula (2)'s `a`) measured from images whose pixels are labelled with their
// class, and the pixel recall and precision a colour file gives on such images. A team
// calibrates to its venue by labelling a few photos (any tool that writes a grey PNG of
// class numbers); the bench calibrates on its own rendered frames (spotkick render --labels,
// spotkick calibrate --scenario).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "vision/color_spec.hpp"

namespace spotkick::vision {

/// An RGB image and its labels: CV_8UC1, 1 + the class's index in the colour file, 0 for a
/// pixel of no class (background, robots' bodies, unlabelled).
struct LabeledImage {
  std::string name;
  cv::Mat rgb;
  cv::Mat labels;
};

struct CalibrationOptions {
  /// Share of a class's (interior) pixels the strict box holds, per dimension: the strict box
  /// starts regions only where a colour is typical.
  double strict_share = 0.95;
  /// Share the loose box holds: regions grow over nearly all of the object.
  double loose_share = 0.998;
  /// Labels are eroded by this many pixels before measuring: edge pixels mix two colours
  /// (anti-aliasing, blur, the lens' interpolation) and belong to neither.
  int erode_px = 1;
  bool fit_a = true;  ///< measure formula (2)'s `a`; false keeps the base file's
  /// Then move the lower intensity and the saturation bounds to the best F-score against
  /// the other pixels (F0.5 for strict: seeds must be right; F1 for loose), which the
  /// quantiles alone ignore (a white line's noisy tail reaching a grey wall). The strict box
  /// is measured against every other pixel (a seed anywhere starts a region); the loose box
  /// only against those within loose_reach_px of the class's own pixels, since it only grows
  /// regions from seeds (dark noisy pixels of a wall far away cannot join the ball).
  bool refine = true;
  int loose_reach_px = 4;
  /// Pairs of classes the venue gives one colour (white goals and white lines): the
  /// refinement of either ignores the other's pixels, so that neither box is cut away from
  /// the shared colour (telling the two apart is the vision's shape tests' job). Precision
  /// in evaluate_colors still counts them against each other.
  std::vector<std::pair<std::string, std::string>> same_colour;
};

/// BASE's classes (names, kinds, order), lambda table and (unless fit_a) `a`, with boxes
/// measured on IMAGES. Throws InputError when a class has no labelled pixel or an image and
/// its labels differ in size.
ColorSpec calibrate_colors(const ColorSpec& base, const std::vector<LabeledImage>& images,
                           const CalibrationOptions& options = {});

struct ClassQuality {
  std::string name;
  long long pixels = 0;  ///< labelled interior pixels
  double strict_recall = 0, strict_precision = 0, loose_recall = 0, loose_precision = 0;
};

/// Per class of SPEC: recall = share of its labelled interior pixels the box takes,
/// precision = share of the pixels the box takes that are labelled with it: anywhere for the
/// strict box, within LOOSE_REACH_PX of the class's pixels for the loose box (what it can
/// add to a region grown from a seed; CalibrationOptions::loose_reach_px).
std::vector<ClassQuality> evaluate_colors(const ColorSpec& spec,
                                          const std::vector<LabeledImage>& images, int erode_px = 1,
                                          int loose_reach_px = 4);

/// SPEC as a colour file (parse_color_spec reads it back to the same spec), after COMMENT's
/// lines as # comments.
std::string color_spec_yaml(const ColorSpec& spec, const std::string& comment);

}  // namespace spotkick::vision
