// The compiled RGB cube against the three-array table it was built from.
#include "vision/color_cube.hpp"

#include <gtest/gtest.h>

#include <random>

namespace spotkick::vision {
namespace {

TEST(ColorCube, AgreesWithTheTableOnEveryColourAndOnImages) {
  const ColorSpec spec =
      load_color_spec(std::string(SPOTKICK_SOURCE_DIR) + "/assets/colors/default.yaml");
  const ColorTable table(spec);
  const ColorCube cube(table);
  EXPECT_GT(cube.palette_size(), 5u);  // at least: nothing, and each class loose + strict
  // Every colour: compare with the brute-force box classifier (independent of the tables).
  long mismatches = 0;
  for (int r = 0; r < 256; ++r)
    for (int g = 0; g < 256; ++g)
      for (int b = 0; b < 256; ++b) mismatches += cube.classify(r, g, b) != classify_brute_force(spec, r, g, b);
  EXPECT_EQ(mismatches, 0);
  std::mt19937 rng(5);
  cv::Mat rgb(97, 131, CV_8UC3), a, b;
  cv::randu(rgb, cv::Scalar::all(0), cv::Scalar::all(256));
  const cv::Mat roi = rgb(cv::Rect(3, 5, 100, 80));  // non-continuous rows
  table.classify_image(roi, a);
  cube.classify_image(roi, b);
  EXPECT_EQ(cv::countNonZero(a != b), 0);
}

}  // namespace
}  // namespace spotkick::vision
