#include "app/overlay.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace spotkick::app {

void draw_regions(cv::Mat& bgr, const std::vector<vision::Region>& regions,
                  const vision::ColorSpec& spec) {
  // Labels sit in a dark box (readable on any background) above their region, moved down a
  // row at a time until they overlap no label already placed.
  std::vector<cv::Rect> placed;
  const cv::Rect image(0, 0, bgr.cols, bgr.rows);
  for (const vision::Region& r : regions) {
    if (!r.kept) continue;
    const int c = r.class_index;
    const cv::Scalar colour((c * 97) % 256, 255 - (c * 53) % 200, (c * 151 + 80) % 256);
    cv::rectangle(bgr, cv::Point(r.x0, r.y0), cv::Point(r.x1, r.y1), colour, 1);
    const std::string& name = spec.classes[c].name;
    int baseline = 0;
    const cv::Size size = cv::getTextSize(name, cv::FONT_HERSHEY_PLAIN, 0.8, 1, &baseline);
    cv::Rect box(std::min(r.x0, bgr.cols - size.width - 2), std::max(0, r.y0 - size.height - 3),
                 size.width + 2, size.height + 3);
    for (int tries = 0; tries < 40; ++tries) {
      const bool clash = std::any_of(placed.begin(), placed.end(),
                                     [&](const cv::Rect& p) { return (p & box).area() > 0; });
      if (!clash) break;
      box.y += box.height;
      if (box.y + box.height > bgr.rows)
        box.y = 0, box.x = std::min(box.x + box.width, bgr.cols - box.width);
    }
    box &= image;
    placed.push_back(box);
    cv::rectangle(bgr, box, cv::Scalar(0, 0, 0), cv::FILLED);
    cv::putText(bgr, name, cv::Point(box.x + 1, box.y + box.height - 2), cv::FONT_HERSHEY_PLAIN,
                0.8, colour, 1);
  }
}

void draw_ball(cv::Mat& bgr, const vision::BallPercept& ball) {
  if (ball.status != vision::SeenStatus::seen) return;
  cv::circle(bgr, cv::Point2d(ball.image_center_px.x(), ball.image_center_px.y()),
             std::max(2, static_cast<int>(ball.image_radius_px)), cv::Scalar(255, 0, 255), 1,
             cv::LINE_AA);
}

void draw_label(cv::Mat& bgr, const std::string& text, int row) {
  const double scale = bgr.cols >= 640 ? 0.6 : 0.4;
  const int h = bgr.cols >= 640 ? 20 : 14;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  cv::rectangle(bgr, cv::Point(0, row * h), cv::Point(size.width + 6, (row + 1) * h),
                cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(bgr, text, cv::Point(3, (row + 1) * h - 4), cv::FONT_HERSHEY_SIMPLEX, scale,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

}  // namespace spotkick::app
