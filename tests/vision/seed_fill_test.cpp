// Seed fill against OpenCV: for each class, the regions must be exactly the 8-connected
// components (cv::connectedComponentsWithStats) of the loose mask that hold a strict pixel.
#include "vision/seed_fill.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "vision/color_table.hpp"

namespace spotkick::vision {
namespace {

ColorSpec spec_with(int n_classes) {
  ColorSpec spec;
  spec.lambda_table = {{20, 0.15},  {40, 0.25},  {80, 0.45},  {160, 0.5},   {320, 0.5},
                       {640, 0.45}, {1280, 0.4}, {2560, 0.4}, {5120, 0.35}, {10240, 0.3}};
  for (int j = 0; j < n_classes; ++j) {
    ColorClass c;
    c.name = "c" + std::to_string(j);
    spec.classes.push_back(c);
  }
  return spec;
}

// Mask image from a text picture: '.' nothing, 'o' loose, 'S' strict + loose (class 0).
cv::Mat picture(const std::vector<std::string>& rows) {
  cv::Mat m(static_cast<int>(rows.size()), static_cast<int>(rows[0].size()), CV_32SC1,
            cv::Scalar(0));
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) {
      const char c = rows[y][x];
      m.at<int>(y, x) = c == 'S'   ? static_cast<int>(strict_bit(0) | loose_bit(0))
                        : c == 'o' ? static_cast<int>(loose_bit(0))
                                   : 0;
    }
  return m;
}

TEST(SeedFill, DiagonalsJoinAndStrictlessComponentsAreDropped) {
  const cv::Mat m = picture({"S.....o", ".o...o.", "..o....", "......S"});
  const std::vector<Region> regions = seed_fill(m, spec_with(1));
  ASSERT_EQ(regions.size(), 2u);  // the o-pair at the top right has no strict pixel
  EXPECT_EQ(regions[0].n_loose, 3);
  EXPECT_EQ(regions[0].n_strict, 1);
  EXPECT_EQ(regions[0].x1, 2);
  EXPECT_EQ(regions[0].y1, 2);
  EXPECT_DOUBLE_EQ(regions[0].cx, 1.0);
  EXPECT_DOUBLE_EQ(regions[0].mu20, 2.0 / 3.0);  // x = 0, 1, 2 about 1
  EXPECT_DOUBLE_EQ(regions[0].mu11, 2.0 / 3.0);
  EXPECT_EQ(regions[1].n_loose, 1);
  EXPECT_EQ(regions[1].first_x, 6);
  EXPECT_EQ(regions[1].first_y, 3);
  EXPECT_FALSE(regions[0].kept);  // under the table's first row (20 px)
}

TEST(SeedFill, AUShapeMergesIntoOneRegionFirstPixelTopLeft) {
  const cv::Mat m = picture({"oo...oS", "oo...oo", "ooooooo"});
  const std::vector<Region> regions = seed_fill(m, spec_with(1));
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions[0].n_loose, 15);
  EXPECT_EQ(regions[0].first_x, 0);
  EXPECT_EQ(regions[0].first_y, 0);
  EXPECT_EQ(regions[0].x0, 0);
  EXPECT_EQ(regions[0].x1, 6);
}

TEST(SeedFill, KeptFollowsTheLambdaTable) {
  // 8 x 5 = 40 loose pixels need lambda >= 0.25: 10 strict pixels pass, 9 do not.
  for (int n_strict : {9, 10}) {
    cv::Mat m(5, 8, CV_32SC1, cv::Scalar(static_cast<int>(loose_bit(0))));
    for (int k = 0; k < n_strict; ++k) m.at<int>(k / 8, k % 8) |= strict_bit(0);
    const std::vector<Region> regions = seed_fill(m, spec_with(1));
    ASSERT_EQ(regions.size(), 1u);
    EXPECT_DOUBLE_EQ(regions[0].lambda, n_strict / 40.0);
    EXPECT_EQ(regions[0].kept, n_strict == 10);
  }
}

// Random blobs and speckle per class; strict is a random subset of loose.
cv::Mat random_masks(std::mt19937& rng, int w, int h, int n_classes, double speckle) {
  cv::Mat masks(h, w, CV_32SC1, cv::Scalar(0));
  std::uniform_real_distribution<double> u(0, 1);
  for (int c = 0; c < n_classes; ++c) {
    cv::Mat loose(h, w, CV_8UC1, cv::Scalar(0));
    for (int k = 0; k < 12; ++k) {
      const cv::Point p(rng() % w, rng() % h);
      if (rng() % 2)
        cv::circle(loose, p, 2 + rng() % 25, 255, -1);
      else
        cv::rectangle(loose, p, p + cv::Point(rng() % 40, rng() % 40), 255, -1);
      cv::line(loose, p, cv::Point(rng() % w, rng() % h), 0, 1 + rng() % 3);  // cuts
    }
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        bool on = loose.at<uchar>(y, x) != 0;
        if (u(rng) < speckle) on = !on;
        if (!on) continue;
        std::uint32_t bits = loose_bit(c);
        if (u(rng) < 0.3) bits |= strict_bit(c);
        masks.at<int>(y, x) |= static_cast<int>(bits);
      }
  }
  return masks;
}

// Compares seed_fill with connectedComponentsWithStats, class by class.
void expect_matches_opencv(const cv::Mat& masks, const ColorSpec& spec) {
  const std::vector<Region> regions = seed_fill(masks, spec);
  size_t next = 0;
  for (int c = 0; c < static_cast<int>(spec.classes.size()); ++c) {
    cv::Mat loose(masks.size(), CV_8UC1), labels, stats, centroids;
    for (int y = 0; y < masks.rows; ++y)
      for (int x = 0; x < masks.cols; ++x)
        loose.at<uchar>(y, x) = (masks.at<int>(y, x) & loose_bit(c)) ? 1 : 0;
    const int n = cv::connectedComponentsWithStats(loose, labels, stats, centroids, 8, CV_32S);
    // Per label: strict count, first pixel and second moments, by brute force.
    std::vector<int> strict(n, 0), first(n, -1);
    std::vector<double> m20(n, 0), m02(n, 0), m11(n, 0);
    for (int y = 0; y < masks.rows; ++y)
      for (int x = 0; x < masks.cols; ++x) {
        const int l = labels.at<int>(y, x);
        if (l == 0) continue;
        if (first[l] < 0) first[l] = y * masks.cols + x;
        if (masks.at<int>(y, x) & strict_bit(c)) ++strict[l];
        const double dx = x - centroids.at<double>(l, 0), dy = y - centroids.at<double>(l, 1);
        m20[l] += dx * dx, m02[l] += dy * dy, m11[l] += dx * dy;
      }
    std::vector<int> order;
    for (int l = 1; l < n; ++l)
      if (strict[l] > 0) order.push_back(l);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return first[a] < first[b]; });
    for (int l : order) {
      ASSERT_LT(next, regions.size()) << "class " << c;
      const Region& r = regions[next++];
      const int area = stats.at<int>(l, cv::CC_STAT_AREA);
      ASSERT_EQ(r.class_index, c);
      ASSERT_EQ(r.n_loose, area);
      ASSERT_EQ(r.n_strict, strict[l]);
      ASSERT_EQ(r.first_y * masks.cols + r.first_x, first[l]);
      ASSERT_EQ(r.x0, stats.at<int>(l, cv::CC_STAT_LEFT));
      ASSERT_EQ(r.y0, stats.at<int>(l, cv::CC_STAT_TOP));
      ASSERT_EQ(r.x1, r.x0 + stats.at<int>(l, cv::CC_STAT_WIDTH) - 1);
      ASSERT_EQ(r.y1, r.y0 + stats.at<int>(l, cv::CC_STAT_HEIGHT) - 1);
      ASSERT_NEAR(r.cx, centroids.at<double>(l, 0), 1e-9);
      ASSERT_NEAR(r.cy, centroids.at<double>(l, 1), 1e-9);
      ASSERT_NEAR(r.mu20, m20[l] / area, 1e-6);
      ASSERT_NEAR(r.mu02, m02[l] / area, 1e-6);
      ASSERT_NEAR(r.mu11, m11[l] / area, 1e-6);
      ASSERT_DOUBLE_EQ(r.lambda, static_cast<double>(strict[l]) / area);
      ASSERT_EQ(r.kept, r.lambda >= lambda_threshold(spec.lambda_table, area));
    }
  }
  EXPECT_EQ(next, regions.size());
}

TEST(SeedFill, MatchesOpenCvOnRandomBlobImages) {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 30; ++trial) {
    const int n_classes = 1 + trial % 16;
    const double speckle = trial % 3 == 0 ? 0.0 : (trial % 3 == 1 ? 0.02 : 0.4);
    const cv::Mat masks = random_masks(rng, 97 + trial, 71 + 2 * trial, n_classes, speckle);
    SCOPED_TRACE("trial " + std::to_string(trial));
    expect_matches_opencv(masks, spec_with(n_classes));
  }
}

TEST(SeedFill, MatchesOpenCvOnALargeFullImage) {
  std::mt19937 rng(99);
  expect_matches_opencv(random_masks(rng, 640, 480, 5, 0.01), spec_with(5));
  // Everything loose and strict: one region touching all four borders.
  cv::Mat full(48, 64, CV_32SC1, cv::Scalar(static_cast<int>(strict_bit(0) | loose_bit(0))));
  const std::vector<Region> regions = seed_fill(full, spec_with(1));
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions[0].n_loose, 48 * 64);
  EXPECT_TRUE(regions[0].kept);
}

TEST(SeedFill, RejectsTheWrongImageType) {
  EXPECT_THROW(seed_fill(cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)), spec_with(1)), std::exception);
}

}  // namespace
}  // namespace spotkick::vision
