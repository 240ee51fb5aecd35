#include "app/overlay.hpp"

#include <opencv2/imgproc.hpp>

namespace spotkick::app {

void draw_regions(cv::Mat& bgr, const std::vector<vision::Region>& regions,
                  const vision::ColorSpec& spec) {
  for (const vision::Region& r : regions) {
    if (!r.kept) continue;
    const int c = r.class_index;
    const cv::Scalar colour((c * 97) % 256, 255 - (c * 53) % 200, (c * 151 + 80) % 256);
    cv::rectangle(bgr, cv::Point(r.x0, r.y0), cv::Point(r.x1, r.y1), colour, 1);
    cv::putText(bgr, spec.classes[c].name, cv::Point(r.x0, std::max(10, r.y0 - 2)),
                cv::FONT_HERSHEY_PLAIN, 0.8, colour, 1);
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
