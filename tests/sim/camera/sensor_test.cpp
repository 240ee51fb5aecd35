#include "sim/camera/sensor.hpp"

#include "sim/camera/illuminant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace spotkick::sim {
namespace {

constexpr int kW = 160, kH = 120;
constexpr double kPeriod = 1.0 / 30.0;

SensorParams quiet() {
  SensorParams p;
  p.auto_white_balance = false;
  p.subframes = 1;
  return p;
}

// Feeds every sub-frame of the next frame the same IMAGE at LIGHT.
void expose_all(Sensor& s, double t, const cv::Mat& image, double light = 1.0) {
  const ExposureSchedule& sched = s.begin_frame(t);
  for (size_t i = 0; i < sched.times_s.size(); ++i)
    s.add_subframe(static_cast<int>(i), image, light);
}

// Linear light as the renderer's float frames carry it, from 8-bit levels (255 = 1).
cv::Mat light(int rows, int cols, cv::Scalar level) {
  return cv::Mat(rows, cols, CV_32FC3, level / 255.0);
}

double mean_level(const cv::Mat& rgb) {
  const cv::Scalar m = cv::mean(rgb);
  return (m[0] + m[1] + m[2]) / (3 * 255.0);
}

TEST(ExposureSchedule, EveryRowIsExposedOnceOverTheSubframes) {
  SensorParams p;
  p.subframes = 4;
  const ExposureSchedule s = exposure_schedule(p, 1.0, 0.008, 50);
  ASSERT_EQ(s.times_s.size(), 4u);
  EXPECT_GT(s.times_s.front(), 1.0 - 0.008 - p.readout_s);
  EXPECT_LT(s.times_s.back(), 1.0);
  for (int r = 0; r < 50; ++r) {
    double sum = 0;
    for (int i = 0; i < 4; ++i) sum += s.weight[static_cast<size_t>(r) * 4 + i];
    EXPECT_NEAR(sum, 1.0, 1e-6) << "row " << r;
  }
  // Rolling shutter: the first row is all early sub-frames, the last all late ones.
  EXPECT_GT(s.weight[0], 0.0f);
  EXPECT_EQ(s.weight[3], 0.0f);
  EXPECT_EQ(s.weight[49 * 4 + 0], 0.0f);
  EXPECT_GT(s.weight[49 * 4 + 3], 0.0f);
}

TEST(Sensor, NoiseIsShotPlusReadNoiseTimesTheGain) {
  SensorParams p = quiet();
  Sensor s(p, kW, kH);
  const cv::Mat grey = light(kH, kW, cv::Scalar(50, 50, 50));
  expose_all(s, 0.0, grey);
  s.settle();
  const double electrons = 50.0 / 255.0 * p.full_well_e * s.exposure_s() / p.exposure_max_s;
  const double dn_per_e = 255.0 * s.gain() / p.full_well_e;
  const double expected_sd = dn_per_e * std::sqrt(electrons + p.read_noise_e * p.read_noise_e);
  Rng rng(3);
  cv::Mat out;
  s.develop(rng, kPeriod, out);
  cv::Scalar mean, sd;
  cv::meanStdDev(out.reshape(1), mean, sd);
  EXPECT_NEAR(mean[0], electrons * dn_per_e, 0.1);
  EXPECT_NEAR(sd[0], expected_sd, 0.04 * expected_sd);
  // Auto exposure had put the mean on its target.
  EXPECT_NEAR(mean[0] / 255.0, p.ae_target, 0.01);
}

TEST(Sensor, AutoExposureCatchesUpWithALightChangeAtItsTimeConstant) {
  SensorParams p = quiet();
  Sensor s(p, kW, kH);
  const cv::Mat grey = light(kH, kW, cv::Scalar(40, 40, 40));
  expose_all(s, 0.0, grey);
  s.settle();
  Rng rng(4);
  cv::Mat out;
  // A cloud halves the light: the frame is dark at once, then recovers in log space as
  // exp(-t / tau) (the gain stays within its limits here).
  for (int k = 0; k < 12; ++k) {
    expose_all(s, (k + 1) * kPeriod, grey, 0.5);
    s.develop(rng, kPeriod, out);
    const double expected =
        p.ae_target * std::exp(std::log(0.5) * std::exp(-k * kPeriod / p.ae_time_constant_s));
    EXPECT_NEAR(mean_level(out), expected, 0.004) << "frame " << k;
  }
}

TEST(Sensor, ClipsAtSaturationUntilTheExposureComesDown) {
  SensorParams p = quiet();
  Sensor s(p, kW, kH);
  cv::Mat scene = light(kH, kW, cv::Scalar(60, 60, 60));
  scene(cv::Rect(0, 0, kW / 2, kH)).setTo(cv::Scalar(120, 120, 120) / 255.0);
  expose_all(s, 0.0, scene);
  s.settle();
  Rng rng(5);
  cv::Mat out;
  expose_all(s, kPeriod, scene, 5.0);  // a spot light comes on
  s.develop(rng, kPeriod, out);
  double lo, hi;
  cv::minMaxLoc(out(cv::Rect(0, 0, kW / 2, kH)).reshape(1), &lo, &hi);
  EXPECT_EQ(lo, 255.0);  // the bright half saturated, not wrapped
  for (int k = 2; k < 40; ++k) {
    expose_all(s, k * kPeriod, scene, 5.0);
    s.develop(rng, kPeriod, out);
  }
  cv::minMaxLoc(out(cv::Rect(0, 0, kW / 2, kH)).reshape(1), &lo, &hi);
  EXPECT_LT(hi, 255.0);  // auto exposure brought it back under saturation
}

TEST(Sensor, AutoWhiteBalanceNeutralisesALampOnTheLocusAndIgnoresColours) {
  SensorParams p = quiet();
  p.auto_white_balance = true;
  Sensor s(p, kW, kH);
  // A white wall under a 3000 K lamp (illuminant.hpp), beside a green field.
  const cv::Vec3d lamp = illuminant_rgb(3000.0);
  cv::Mat scene = light(kH, kW, cv::Scalar(5, 120, 15));
  scene(cv::Rect(0, 0, kW / 4, kH)).setTo(cv::Scalar(lamp[0], lamp[1], lamp[2]) * 0.6);
  expose_all(s, 0.0, scene);
  s.settle();
  EXPECT_NEAR(s.white_balance()[0], lamp[1] / lamp[0], 0.01);
  EXPECT_NEAR(s.white_balance()[2], lamp[1] / lamp[2], 0.02);
  Rng rng(6);
  cv::Mat out;
  s.develop(rng, kPeriod, out);
  const cv::Scalar wall = cv::mean(out(cv::Rect(0, 0, kW / 4, kH)));
  EXPECT_NEAR(wall[0] / wall[1], 1.0, 0.02);
  EXPECT_NEAR(wall[2] / wall[1], 1.0, 0.03);
  // Nothing white in view: the gains stay where they were.
  Sensor green(p, kW, kH);
  expose_all(green, 0.0, light(kH, kW, cv::Scalar(5, 120, 15)));
  green.settle();
  EXPECT_EQ(green.white_balance()[0], 1.0);
  EXPECT_EQ(green.white_balance()[2], 1.0);
}

TEST(Sensor, AMovingEdgeBlursAndLeansUnderTheRollingShutter) {
  SensorParams p = quiet();
  p.subframes = 6;
  p.read_noise_e = 0.0;
  p.full_well_e = 1e7;  // next to no shot noise
  Sensor s(p, kW, kH);
  const ExposureSchedule& sched = s.begin_frame(0.0);
  // A white edge moving right by 8 px per sub-frame.
  for (size_t i = 0; i < sched.times_s.size(); ++i) {
    cv::Mat img = light(kH, kW, cv::Scalar(20, 20, 20));
    img(cv::Rect(0, 0, 60 + 8 * static_cast<int>(i), kH)).setTo(cv::Scalar(100, 100, 100) / 255.0);
    s.add_subframe(static_cast<int>(i), img, 1.0);
  }
  Rng rng(7);
  cv::Mat out;
  s.develop(rng, kPeriod, out);
  // Where each row's edge is: the column where the level crosses half way.
  const auto edge_of = [&](int row) {
    const cv::Mat grey = out.row(row).reshape(1).colRange(0, kW * 3);
    const double lo = grey.at<unsigned char>(0, 3 * (kW - 1)), hi = grey.at<unsigned char>(0, 0);
    int blurred = 0;
    double crossing = -1;
    for (int u = 0; u < kW; ++u) {
      const double v = grey.at<unsigned char>(0, 3 * u);
      if (v > lo + 2 && v < hi - 2) ++blurred;
      if (crossing < 0 && v < 0.5 * (lo + hi)) crossing = u;
    }
    return std::make_pair(crossing, blurred);
  };
  const auto top = edge_of(0), bottom = edge_of(kH - 1);
  EXPECT_GT(top.second, 5);                 // smeared over several columns
  EXPECT_GT(bottom.first, top.first + 10);  // later rows see the edge further on
}

TEST(JpegRoundTrip, IsDeterministicAndCloseAtHighQuality) {
  cv::Mat img(120, 160, CV_8UC3);
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u)
      img.at<cv::Vec3b>(v, u) =
          cv::Vec3b(static_cast<unsigned char>(u), static_cast<unsigned char>(v),
                    static_cast<unsigned char>(128 + 60 * std::sin(u * 0.1)));
  cv::Mat a, b;
  jpeg_round_trip(img, 90, a);
  jpeg_round_trip(img, 90, b);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(img, a, cv::NORM_INF), 0.0);  // it did compress
  EXPECT_GT(cv::PSNR(img, a), 35.0);
  cv::Mat low;
  jpeg_round_trip(img, 20, low);
  EXPECT_LT(cv::PSNR(img, low), cv::PSNR(img, a));
}

}  // namespace
}  // namespace spotkick::sim
