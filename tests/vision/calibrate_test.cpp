#include "vision/calibrate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "vision/color_table.hpp"
#include "vision/hsi.hpp"

namespace spotkick::vision {
namespace {

// Two classes on a grey background: an orange disc (chromatic) and a white bar
// (achromatic), each pixel's colour drawn around its albedo with seeded noise.
std::vector<LabeledImage> scenes(int count, double noise) {
  Rng rng(11);
  std::vector<LabeledImage> out;
  for (int n = 0; n < count; ++n) {
    LabeledImage im;
    im.name = "scene" + std::to_string(n);
    im.rgb.create(60, 80, CV_8UC3);
    im.labels = cv::Mat::zeros(60, 80, CV_8UC1);
    const double shade = rng.uniform(0.7, 1.0);
    for (int y = 0; y < 60; ++y)
      for (int x = 0; x < 80; ++x) {
        double r = 120, g = 125, b = 130;  // background
        int label = 0;
        if (std::hypot(x - 25, y - 30) < 12) r = 230, g = 105, b = 12, label = 1;
        if (x > 50 && x < 70 && y > 20 && y < 40) r = g = b = 220, label = 2;
        const auto level = [&](double v) {
          return static_cast<unsigned char>(
              std::clamp(v * shade + noise * rng.normal(), 0.0, 255.0));
        };
        im.rgb.at<cv::Vec3b>(y, x) = cv::Vec3b(level(r), level(g), level(b));
        im.labels.at<unsigned char>(y, x) = static_cast<unsigned char>(label);
      }
    out.push_back(std::move(im));
  }
  return out;
}

ColorSpec base_spec() {
  ColorSpec s;
  s.a = 0.5;
  s.lambda_table = {{20, 0.15}, {10240, 0.3}};
  ColorClass ball;
  ball.name = "ball";
  ball.kind = ColorKind::chromatic;
  ColorClass line;
  line.name = "line";
  line.kind = ColorKind::achromatic;
  s.classes = {ball, line};
  return s;
}

TEST(Calibrate, BoxesHoldTheirClassAndKeepTheBackgroundOut) {
  const std::vector<LabeledImage> images = scenes(6, 4.0);
  const ColorSpec spec = calibrate_colors(base_spec(), images);
  const std::vector<ClassQuality> q = evaluate_colors(spec, images);
  ASSERT_EQ(q.size(), 2u);
  for (const ClassQuality& c : q) {
    EXPECT_GT(c.loose_recall, 0.99) << c.name;
    EXPECT_GT(c.strict_recall, 0.85) << c.name;
    EXPECT_GT(c.strict_precision, 0.97) << c.name;
    EXPECT_GT(c.loose_precision, 0.95) << c.name;
    EXPECT_LE(c.strict_recall, c.loose_recall) << c.name;
  }
  // The orange's hue (about 14 of 256) is inside both hue windows; the grey background
  // (s8 about 10) is outside the line's saturation bound or inside it but darker.
  const Hsi8 orange = quantize_hsi(230, 105, 12);
  EXPECT_TRUE(spec.classes[0].strict.contains(orange.h, orange.s, orange.i));
  // Formula (2): the orange is chromatic, the white achromatic under the fitted a.
  const ColorTable table(spec);
  EXPECT_NE(table.classify(230, 105, 12) & 1u, 0u);
  EXPECT_NE(table.classify(220, 220, 220) & 2u, 0u);
  EXPECT_EQ(table.classify(120, 125, 130) & 0x30003u, 0u);  // background: no class at all
}

TEST(Calibrate, RecallAndPrecisionCountPixelsAsABruteForceCountDoes) {
  const std::vector<LabeledImage> images = scenes(2, 6.0);
  const ColorSpec spec = calibrate_colors(base_spec(), images);
  const std::vector<ClassQuality> q = evaluate_colors(spec, images, 0);
  for (size_t c = 0; c < 2; ++c) {
    long long labelled = 0, hit = 0, taken = 0, right = 0;
    for (const LabeledImage& im : images)
      for (int y = 0; y < im.rgb.rows; ++y)
        for (int x = 0; x < im.rgb.cols; ++x) {
          const cv::Vec3b p = im.rgb.at<cv::Vec3b>(y, x);
          const Hsi8 h = quantize_hsi(p[0], p[1], p[2]);
          const ColorClass& k = spec.classes[c];
          const bool chromatic = h.s > std::floor(255 - spec.a * h.i);
          const bool in =
              chromatic == (k.kind == ColorKind::chromatic) && k.strict.contains(h.h, h.s, h.i);
          const bool mine = im.labels.at<unsigned char>(y, x) == c + 1;
          labelled += mine, hit += mine && in, taken += in, right += in && mine;
        }
    EXPECT_EQ(q[c].pixels, labelled);
    EXPECT_DOUBLE_EQ(q[c].strict_recall, static_cast<double>(hit) / labelled);
    EXPECT_DOUBLE_EQ(q[c].strict_precision, static_cast<double>(right) / taken);
  }
}

TEST(Calibrate, TheWrittenFileReadsBackAsTheSameSpec) {
  const ColorSpec spec = calibrate_colors(base_spec(), scenes(3, 4.0));
  const ColorSpec back = parse_color_spec(color_spec_yaml(spec, "a test\nsecond line"), "x.yaml");
  EXPECT_NEAR(back.a, spec.a, 0.005);
  ASSERT_EQ(back.classes.size(), spec.classes.size());
  for (size_t c = 0; c < spec.classes.size(); ++c) {
    const ColorBox &a = spec.classes[c].loose, &b = back.classes[c].loose;
    EXPECT_EQ(a.hue_lo, b.hue_lo);
    EXPECT_EQ(a.hue_hi, b.hue_hi);
    EXPECT_EQ(a.sat_min, b.sat_min);
    EXPECT_EQ(a.sat_max, b.sat_max);
    EXPECT_EQ(a.int_lo, b.int_lo);
  }
}

// A scene of the venue's troubles, drawn with seeded noise: an orange disc whose lower half
// is in shade (0.4 of its light), a large unlabelled patch far from it of that shaded orange
// (a dark thing of the ball's hue), a long white bar shaded from 150 to 240 (line) and a
// white square at 190 (goal: white goals are the lines' colour). DARK_LINE paints the bar
// black instead.
std::vector<LabeledImage> venue_scenes(int count, bool dark_line = false) {
  Rng rng(5);
  std::vector<LabeledImage> out;
  for (int n = 0; n < count; ++n) {
    LabeledImage im;
    im.name = "venue" + std::to_string(n);
    im.rgb.create(60, 120, CV_8UC3);
    im.labels = cv::Mat::zeros(60, 120, CV_8UC1);
    for (int y = 0; y < 60; ++y)
      for (int x = 0; x < 120; ++x) {
        double r = 60, g = 120, b = 40, f = 1.0;  // turf-like background
        int label = 0;
        if (std::hypot(x - 20, y - 30) < 12)
          r = 230, g = 105, b = 12, label = 1, f = y > 30 ? 0.4 : 1.0;
        if (x >= 40 && x < 80) r = 230, g = 105, b = 12, f = 0.4;  // the dark orange patch
        if (x >= 45 && x < 115 && y > 5 && y < 15)                 // line
          r = g = b = dark_line ? 20.0 : 150.0 + 90.0 * (x - 45) / 70.0, label = 2;
        if (x > 95 && x < 105 && y > 25 && y < 55) r = g = b = 190, label = 3;  // goal
        const auto level = [&](double v) {
          return static_cast<unsigned char>(std::clamp(v * f + 3.0 * rng.normal(), 0.0, 255.0));
        };
        im.rgb.at<cv::Vec3b>(y, x) = cv::Vec3b(level(r), level(g), level(b));
        im.labels.at<unsigned char>(y, x) = static_cast<unsigned char>(label);
      }
    out.push_back(std::move(im));
  }
  return out;
}

ColorSpec venue_spec() {
  ColorSpec s = base_spec();
  ColorClass goal;
  goal.name = "goal";
  goal.kind = ColorKind::achromatic;
  s.classes.push_back(goal);
  return s;
}

// The loose box only grows regions from seeds, so a dark thing of the ball's colour far
// from any ball must not cut the ball's shaded half out of it; measured against every pixel
// (a reach that covers the image) it does.
TEST(Calibrate, TheLooseBoxIsCutOnlyByWhatLiesNearTheClass) {
  const std::vector<LabeledImage> images = venue_scenes(4);
  const ColorSpec near = calibrate_colors(venue_spec(), images);
  CalibrationOptions everywhere;
  everywhere.loose_reach_px = 1000;
  const ColorSpec far = calibrate_colors(venue_spec(), images, everywhere);
  const double near_recall = evaluate_colors(near, images)[0].loose_recall;
  const double far_recall = evaluate_colors(far, images, 1, 1000)[0].loose_recall;
  EXPECT_GT(near_recall, 0.97);
  EXPECT_LT(far_recall, 0.8);  // the shaded half lost
  // Near the ball the loose box takes little else.
  EXPECT_GT(evaluate_colors(near, images)[0].loose_precision, 0.9);
}

bool same_box(const ColorBox& a, const ColorBox& b) {
  return a.hue_lo == b.hue_lo && a.hue_hi == b.hue_hi && a.sat_min == b.sat_min &&
         a.sat_max == b.sat_max && a.int_lo == b.int_lo && a.int_hi == b.int_hi;
}

// Goal and line declared of one colour: the goal's boxes do not depend on the line's pixels
// at all (the same boxes whether the bar is white or black); refined against each other,
// the line's dim end pushes the goal's lower intensity bound up.
TEST(Calibrate, AClassOfTheSameColourAsAnotherIsNotCutByIt) {
  const std::vector<LabeledImage> white = venue_scenes(3), black = venue_scenes(3, true);
  CalibrationOptions shared;
  shared.fit_a = false;  // a is fitted on every class (the bar's colour would move it)
  shared.same_colour = {{"goal", "line"}};
  const ColorSpec with_white = calibrate_colors(venue_spec(), white, shared);
  const ColorSpec with_black = calibrate_colors(venue_spec(), black, shared);
  EXPECT_TRUE(same_box(with_white.classes[2].strict, with_black.classes[2].strict));
  EXPECT_TRUE(same_box(with_white.classes[2].loose, with_black.classes[2].loose));
  CalibrationOptions apart = shared;
  apart.same_colour.clear();
  const ColorSpec cut = calibrate_colors(venue_spec(), white, apart);
  EXPECT_GT(cut.classes[2].strict.int_lo, with_white.classes[2].strict.int_lo);
  shared.same_colour = {{"goal", "post"}};
  EXPECT_THROW(calibrate_colors(venue_spec(), white, shared), InputError);
}

TEST(Calibrate, AClassWithoutPixelsIsAnError) {
  std::vector<LabeledImage> images = scenes(1, 4.0);
  images[0].labels.setTo(0, images[0].labels == 2);  // no line pixel left
  EXPECT_THROW(calibrate_colors(base_spec(), images), InputError);
}

}  // namespace
}  // namespace spotkick::vision
