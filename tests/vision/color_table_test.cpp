// The three-array look-up table against the brute-force box classifier.
#include "vision/color_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <random>

#include "vision/hsi.hpp"

namespace spotkick::vision {
namespace {

ColorSpec shipped(const char* name) {
  return load_color_spec(std::string(SPOTKICK_SOURCE_DIR) + "/assets/colors/" + name);
}

// A random but valid spec: N classes, random kinds, wrapping hues, loose containing strict.
ColorSpec random_spec(std::mt19937& rng, int n) {
  std::uniform_int_distribution<int> byte(0, 255);
  ColorSpec spec;
  spec.a = std::uniform_real_distribution<double>(0.2, 3.0)(rng);
  spec.lambda_table = {{20, 0.15}, {10240, 0.3}};
  for (int j = 0; j < n; ++j) {
    ColorClass c;
    c.name = "c" + std::to_string(j);
    c.kind = rng() % 3 == 0 ? ColorKind::achromatic : ColorKind::chromatic;
    const int h0 = byte(rng), hw = byte(rng) % 80, grow = byte(rng) % 20;
    const int s0 = byte(rng) % 200, i0 = byte(rng) % 150, iw = byte(rng) % 100;
    c.strict.int_lo = i0;
    c.strict.int_hi = std::min(255, i0 + iw);
    c.loose.int_lo = std::max(0, i0 - grow);
    c.loose.int_hi = std::min(255, i0 + iw + grow);
    if (c.kind == ColorKind::chromatic) {
      c.strict.hue_lo = h0;
      c.strict.hue_hi = (h0 + hw) % 256;  // wraps when h0 + hw > 255
      c.loose.hue_lo = (h0 - grow + 256) % 256;
      c.loose.hue_hi = (h0 + hw + grow) % 256;
      if (hw + 2 * grow >= 255) c.loose.hue_lo = 0, c.loose.hue_hi = 255;
      c.strict.sat_min = s0 + grow;
      c.loose.sat_min = s0;
    } else {
      c.strict.sat_max = s0;
      c.loose.sat_max = std::min(255, s0 + grow);
    }
    spec.classes.push_back(c);
  }
  return spec;
}

TEST(ColorTable, BitLayoutAndFormula2Mask) {
  ColorSpec spec;
  spec.a = 0.5;
  ColorClass red;  // chromatic, hue around 0
  red.name = "red";
  red.strict.hue_lo = 250, red.strict.hue_hi = 5, red.strict.sat_min = 200;
  red.loose.hue_lo = 240, red.loose.hue_hi = 10, red.loose.sat_min = 100;
  ColorClass white;
  white.name = "white";
  white.kind = ColorKind::achromatic;
  white.strict.int_lo = 200, white.strict.sat_max = 10;
  white.loose.int_lo = 150, white.loose.sat_max = 30;
  spec.classes = {red, white};
  const ColorTable table(spec);
  // Pure red: h 0, s 255, i 85; chromatic since 255 > 255 - 42.5.
  EXPECT_EQ(table.classify(255, 0, 0), strict_bit(0) | loose_bit(0));
  // White: h 0, s 0, i 255 -> achromatic; it also lies in red's hue box, but is masked out.
  EXPECT_EQ(table.classify(255, 255, 255), strict_bit(1) | loose_bit(1));
  // (180, 170, 170): s8 = floor(255 * (1 - 170/173.33) + 0.5) = 5, i8 173: loose white only.
  EXPECT_EQ(table.classify(180, 170, 170), loose_bit(1));
  // The raw tables hold both kinds; only the mask separates them.
  EXPECT_EQ(table.h_class()[0] & (strict_bit(0) | strict_bit(1)), strict_bit(0) | strict_bit(1));
  EXPECT_EQ(table.s_class()[150], loose_bit(0));
}

TEST(ColorTable, AgreesWithBruteForceOnEveryColourOfTheDefaultFile) {
  const ColorSpec spec = shipped("default.yaml");
  const ColorTable table(spec);
  long mismatches = 0;
  for (int r = 0; r < 256; ++r)
    for (int g = 0; g < 256; ++g)
      for (int b = 0; b < 256; ++b)
        mismatches += table.classify(r, g, b) != classify_brute_force(spec, r, g, b);
  EXPECT_EQ(mismatches, 0);
}

TEST(ColorTable, AgreesWithBruteForceOnRandomSpecsAndImages) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const ColorSpec spec = random_spec(rng, 1 + trial % 16);
    const ColorTable table(spec);
    cv::Mat rgb(120, 160, CV_8UC3), masks;
    cv::randu(rgb, cv::Scalar::all(0), cv::Scalar::all(256));
    table.classify_image(rgb, masks);
    ASSERT_EQ(masks.type(), CV_32SC1);
    for (int y = 0; y < rgb.rows; ++y)
      for (int x = 0; x < rgb.cols; ++x) {
        const cv::Vec3b p = rgb.at<cv::Vec3b>(y, x);
        ASSERT_EQ(static_cast<std::uint32_t>(masks.at<int>(y, x)),
                  classify_brute_force(spec, p[0], p[1], p[2]))
            << "trial " << trial << " pixel " << x << "," << y;
      }
    // And a large random sample of single colours (image pixels rarely hit box edges).
    for (int k = 0; k < 200000; ++k) {
      const std::uint32_t v = rng();
      ASSERT_EQ(table.classify(v & 255, (v >> 8) & 255, (v >> 16) & 255),
                classify_brute_force(spec, v & 255, (v >> 8) & 255, (v >> 16) & 255));
    }
  }
}

// The renderer's colour of ALBEDO at light SCALE on a face with lambert factor F (n.l).
cv::Vec3b lit(const double albedo[3], double scale, double f, const double tint[3]) {
  cv::Vec3b p;
  for (int k = 0; k < 3; ++k)
    p[k] = static_cast<uchar>(
        std::floor(255 * std::min(1.0, albedo[k] * (0.45 + 0.55 * f) * scale) * tint[k] + 0.5));
  return p;
}

// How many of the lit colours of ALBEDO get class J's loose (and strict) bit.
std::pair<int, int> coverage(const ColorTable& table, int j, const double albedo[3],
                             std::initializer_list<double> scales, bool tinted, int& total) {
  const double tints[3][3] = {{1, 1, 1}, {1.0, 0.92, 0.8}, {0.85, 0.93, 1.0}};
  int loose = 0, strict = 0;
  total = 0;
  for (double scale : scales)
    for (double f = 0; f <= 1.0001; f += 0.1)
      for (int t = 0; t < (tinted ? 3 : 1); ++t) {
        const cv::Vec3b p = lit(albedo, scale, f, tints[t]);
        const std::uint32_t m = table.classify(p[0], p[1], p[2]);
        loose += (m & loose_bit(j)) != 0;
        strict += (m & strict_bit(j)) != 0;
        ++total;
      }
  return {loose, strict};
}

// The claims of assets/colors/README.md, measured on the renderer's albedos.
TEST(ColorTable, ShippedFilesCoverTheRenderedColours) {
  const double ball[3] = {1.0, 0.45, 0.05}, goal[3] = {0.95, 0.85, 0.10},
               keeper[3] = {0.10, 0.25, 0.85}, line[3] = {0.95, 0.95, 0.95};
  int n = 0;
  const ColorTable normal(shipped("default.yaml"));
  for (const double* albedo : {ball, goal}) {
    const auto [loose, strict] = coverage(normal, albedo == ball ? 0 : 1, albedo,
                                          {0.75, 0.9, 1.0, 1.15, 1.3}, true, n);
    EXPECT_EQ(loose, n);
    EXPECT_EQ(strict, n);
  }
  // Keeper: every face at neutral light scale >= 1, ambient-only faces included.
  auto [k_loose, k_strict] = coverage(normal, 2, keeper, {1.0, 1.15, 1.3}, false, n);
  EXPECT_EQ(k_loose, n);
  EXPECT_EQ(k_strict, n);
  // Line: only the darker faces stay achromatic under a = 1.5 (README).
  auto [l_loose, l_strict] = coverage(normal, 4, line, {0.65, 0.7}, false, n);
  EXPECT_EQ(l_loose, n);
  const ColorTable dim(shipped("dim.yaml"));
  for (const double* albedo : {ball, goal}) {
    const auto [loose, strict] =
        coverage(dim, albedo == ball ? 0 : 1, albedo, {0.45, 0.5, 0.55, 0.6}, true, n);
    EXPECT_EQ(loose, n);
    EXPECT_EQ(strict, n);
  }
  std::tie(k_loose, k_strict) = coverage(dim, 2, keeper, {0.5, 0.55, 0.6}, false, n);
  EXPECT_GE(k_loose, n * 8 / 10);
  std::tie(l_loose, l_strict) = coverage(dim, 4, line, {0.45, 0.5}, false, n);
  EXPECT_GE(l_loose, n / 2);
}

}  // namespace
}  // namespace spotkick::vision
