// Drawing vision results over frames, for `vision --overlay` and `run --record`.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vision/color_spec.hpp"
#include "vision/percepts.hpp"
#include "vision/seed_fill.hpp"

namespace spotkick::app {

/// Kept regions: box and class name, in a colour per class (BGR image).
void draw_regions(cv::Mat& bgr, const std::vector<vision::Region>& regions,
                  const vision::ColorSpec& spec);
/// The ball percept's image circle.
void draw_ball(cv::Mat& bgr, const vision::BallPercept& ball);
/// A line of text with a dark backing at the top-left, row ROW.
void draw_label(cv::Mat& bgr, const std::string& text, int row);

}  // namespace spotkick::app
