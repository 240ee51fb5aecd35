#include "sim/camera/lens_remap.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace spotkick::sim {
namespace {

vision::CameraIntrinsics wide_lens() {
  vision::CameraIntrinsics k = vision::CameraIntrinsics::from_hfov(320, 240, 60.0 * M_PI / 180.0);
  k.distortion = {-0.30, 0.10, 0.0005, -0.0003, 0.0};
  return k;
}

// A smooth pattern over the ideal image plane (normalised coordinates), 8-bit.
double pattern(double x, double y) { return 127.5 + 100.0 * std::sin(9.0 * x) * std::cos(7.0 * y); }

TEST(LensRemap, WithoutDistortionTheSourceIsTheCameraAndTheRemapACopy) {
  const vision::CameraIntrinsics k = vision::CameraIntrinsics::from_hfov(64, 48, 1.0);
  const LensRemap lens(k);
  EXPECT_TRUE(lens.identity());
  EXPECT_EQ(lens.source().width, 64);
  cv::Mat img(48, 64, CV_8UC3, cv::Scalar(1, 2, 3)), out;
  lens.apply(img, out);
  EXPECT_EQ(cv::norm(img, out, cv::NORM_INF), 0.0);
}

TEST(LensRemap, EveryPixelShowsWhatItsUndistortedRaySees) {
  const vision::CameraIntrinsics k = wide_lens();
  const LensRemap lens(k);
  const vision::CameraIntrinsics& src = lens.source();
  // The source covers the barrel lens' wider view with the camera's own focal length.
  EXPECT_DOUBLE_EQ(src.fx, k.fx);
  EXPECT_TRUE(src.distortion.is_zero());
  EXPECT_GT(src.width, k.width);
  EXPECT_GT(src.height, k.height);
  cv::Mat rendered(src.height, src.width, CV_8UC1);
  for (int v = 0; v < src.height; ++v)
    for (int u = 0; u < src.width; ++u)
      rendered.at<unsigned char>(v, u) = static_cast<unsigned char>(
          std::lround(pattern((u - src.cx) / src.fx, (v - src.cy) / src.fy)));
  cv::Mat out;
  lens.apply(rendered, out);
  ASSERT_EQ(out.size(), cv::Size(k.width, k.height));
  // Against the pattern at each pixel's ray (vision::CameraIntrinsics::normalized_of): the
  // bilinear remap of an 8-bit image is within a level or two where the pattern is smooth.
  double worst = 0.0;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector2d xy = *k.normalized_of(Eigen::Vector2d(u, v));
      worst = std::max(worst, std::abs(out.at<unsigned char>(v, u) - pattern(xy.x(), xy.y())));
    }
  EXPECT_LT(worst, 2.5);
}

TEST(LensRemap, RefusesALensThatFoldsInsideTheImage) {
  vision::CameraIntrinsics k = wide_lens();
  k.distortion = {-1.2, 0.0, 0.0, 0.0, 0.0};
  EXPECT_THROW(LensRemap{k}, std::exception);
}

}  // namespace
}  // namespace spotkick::sim
