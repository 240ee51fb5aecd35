// The compiled RGB cube against the three-array table it was built from.
#include "vision/color_cube.hpp"
#include "tests/support/source_paths.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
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
      for (int b = 0; b < 256; ++b)
        mismatches += cube.classify(r, g, b) != classify_brute_force(spec, r, g, b);
  EXPECT_EQ(mismatches, 0);
  std::mt19937 rng(5);
  cv::Mat rgb(97, 131, CV_8UC3), a, b;
  cv::randu(rgb, cv::Scalar::all(0), cv::Scalar::all(256));
  const cv::Mat roi = rgb(cv::Rect(3, 5, 100, 80));  // non-continuous rows
  table.classify_image(roi, a);
  cube.classify_image(roi, b);
  EXPECT_EQ(cv::countNonZero(a != b), 0);
}

// Blocky random images (runs of equal colours, as rendered frames have) through the fast
// seed fill and through the exact masks + seed_fill: the same regions, field for field.
TEST(ColorCube, FastSeedFillEqualsTheExactPath) {
  ColorSpec spec =
      load_color_spec(std::string(SPOTKICK_SOURCE_DIR) + "/assets/colors/default.yaml");
  spec.a = 0.8;
  const ColorTable table(spec);
  const ColorCube cube(table);
  std::mt19937 rng(11);
  // A few colours near the class boxes' edges, painted as random rectangles.
  const cv::Vec3b colours[] = {{250, 115, 13},  {200, 90, 10},   {120, 40, 30}, {240, 215, 25},
                               {12, 50, 230},   {5, 128, 15},    {4, 60, 9},    {242, 242, 242},
                               {150, 150, 150}, {140, 153, 166}, {0, 0, 0}};
  for (int trial = 0; trial < 30; ++trial) {
    cv::Mat rgb(90 + trial, 120 + 3 * trial, CV_8UC3, cv::Scalar::all(0));
    for (int k = 0; k < 60; ++k) {
      const cv::Vec3b c = colours[rng() % 11];
      const cv::Point p(rng() % rgb.cols, rng() % rgb.rows);
      cv::rectangle(rgb, p, p + cv::Point(rng() % 25, rng() % 15), cv::Scalar(c[0], c[1], c[2]),
                    -1);
    }
    cv::Mat noise(rgb.size(), CV_8UC3);
    cv::randu(noise, cv::Scalar::all(0), cv::Scalar::all(trial % 3 == 0 ? 3 : 1));
    rgb += noise;
    const cv::Mat roi = rgb(cv::Rect(1, 2, rgb.cols - 3, rgb.rows - 4));  // non-continuous
    cv::Mat masks, index;
    table.classify_image(roi, masks);
    const std::vector<Region> want = seed_fill(masks, spec);
    const std::vector<Region> got = seed_fill_fast(roi, cube, spec, &index);
    ASSERT_EQ(got.size(), want.size()) << "trial " << trial;
    for (size_t k = 0; k < want.size(); ++k) {
      EXPECT_EQ(got[k].class_index, want[k].class_index);
      EXPECT_EQ(got[k].n_loose, want[k].n_loose);
      EXPECT_EQ(got[k].n_strict, want[k].n_strict);
      EXPECT_EQ(got[k].kept, want[k].kept);
      EXPECT_EQ(got[k].first_x, want[k].first_x);
      EXPECT_EQ(got[k].first_y, want[k].first_y);
      EXPECT_EQ(got[k].x1, want[k].x1);
      EXPECT_EQ(got[k].y1, want[k].y1);
      EXPECT_EQ(got[k].cx, want[k].cx);
      EXPECT_EQ(got[k].mu11, want[k].mu11);
    }
    // The index image maps back to the same masks.
    for (int y = 0; y < roi.rows; ++y)
      for (int x = 0; x < roi.cols; ++x)
        ASSERT_EQ(cube.palette()[index.at<std::uint8_t>(y, x)], masks.at<std::uint32_t>(y, x));
  }
}

TEST(ColorCube, SegmentRowCutsWhereTheMaskChanges) {
  const ColorSpec spec =
      load_color_spec(std::string(SPOTKICK_SOURCE_DIR) + "/assets/colors/default.yaml");
  const ColorTable table(spec);
  const ColorCube cube(table);
  // ball, ball (another orange), field, field, black, black: 3 segments.
  const std::uint8_t row[] = {250, 115, 13, 240, 110, 12, 5, 128, 15, 5, 128, 15, 0, 0, 0, 1, 0, 0};
  std::vector<MaskSegment> segments;
  std::uint8_t index[6];
  cube.segment_row(row, 6, segments, index);
  ASSERT_EQ(segments.size(), 3u);
  EXPECT_EQ(segments[0].x, 0);
  EXPECT_EQ(segments[0].mask, table.classify(250, 115, 13));
  EXPECT_EQ(segments[1].x, 2);
  EXPECT_EQ(segments[1].mask, table.classify(5, 128, 15));
  EXPECT_EQ(segments[2].x, 4);
  EXPECT_EQ(segments[2].mask, 0u);
  EXPECT_EQ(index[0], index[1]);
  EXPECT_EQ(index[4], index[5]);
}

// The cube is built in slices on several threads and their palettes merged: any thread
// count gives the same palette (first appearance over the whole cube) and the same index for
// every colour, and a single thread is the plain serial pass.
TEST(ColorCube, EveryThreadCountBuildsTheSameCube) {
  const ColorSpec spec =
      load_color_spec(std::string(SPOTKICK_SOURCE_DIR) + "/assets/colors/dim.yaml");
  const ColorTable table(spec);
  const ColorCube serial(table, 1);
  for (unsigned threads : {2u, 3u, 4u, 7u}) {
    const ColorCube cube(table, threads);
    ASSERT_EQ(cube.palette(), serial.palette()) << threads;
    long differ = 0;
    for (int r = 0; r < 256; ++r)
      for (int g = 0; g < 256; ++g)
        for (int b = 0; b < 256; ++b) differ += cube.index(r, g, b) != serial.index(r, g, b);
    EXPECT_EQ(differ, 0) << threads;
  }
}

}  // namespace
}  // namespace spotkick::vision
