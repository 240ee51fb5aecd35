// The three-array look-up table against the brute-force box classifier.
#include "vision/color_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "tests/support/source_paths.hpp"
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

// The renderer's colour (sim/render/render_scene.hpp Lighting, neutral tint) of ALBEDO under a
// profile's AMBIENT and DIFFUSE light, on a face with lambert factor F (n.l), times the
// spot factor SPOT (1 outside spot lighting).
cv::Vec3b lit(const double albedo[3], double ambient, double diffuse, double f, double spot) {
  cv::Vec3b p;
  for (int k = 0; k < 3; ++k)
    p[k] = static_cast<uchar>(
        std::floor(255 * std::clamp(albedo[k] * (ambient + diffuse * f) * spot, 0.0, 1.0) + 0.5));
  return p;
}

struct Profile {
  double ambient, diffuse;
  bool spot;  // darkened away from the penalty mark: 1 - 0.5 min(1, d / 4 m)^2
};
const Profile kUniform{0.45, 0.55, false}, kBright{0.60, 0.70, false}, kSpot{0.50, 0.60, true},
    kDim{0.22, 0.28, false};
// Darkest spot factor each object meets in the shipped scenes: the ball lies on the mark;
// goal and keeper stand within 2.1 m of it (factor >= 0.86); the kicker sees the ground
// up to 4 m behind it (factor 0.5 at 4 m).
constexpr double kSpotBall = 1.0, kSpotGoal = 0.86, kSpotGround = 0.5;
// The ground's lambert factor: n = z, to_sun = normalized(-0.4, 0.3, 1.0).
const double kGroundF = 1.0 / std::sqrt(0.16 + 0.09 + 1.0);

// Whether every lit colour of ALBEDO (faces F in FACES, spot factors down to SPOT_MIN in
// spot light) gets class J's strict and loose bits and no other class's bit.
void expect_covered(const ColorTable& table, int j, const double albedo[3], const Profile& p,
                    std::initializer_list<double> faces, double spot_min, const char* what) {
  if (!p.spot) spot_min = 1.0;
  for (double f : faces)
    for (double spot = 1.0; spot >= spot_min - 1e-9; spot -= 0.02) {
      const cv::Vec3b c = lit(albedo, p.ambient, p.diffuse, f, spot);
      const std::uint32_t m = table.classify(c[0], c[1], c[2]);
      EXPECT_EQ(m, strict_bit(j) | loose_bit(j))
          << what << " f " << f << " spot " << spot << " rgb " << int(c[0]) << "," << int(c[1])
          << "," << int(c[2]);
    }
}

// The claims of assets/colors/README.md for the ideal camera's files, on the albedos of
// sim/episode/scene_draw.hpp.
TEST(ColorTable, ShippedFilesCoverTheRenderedColours) {
  const double ball[3] = {1.0, 0.45, 0.05}, goal[3] = {0.95, 0.85, 0.10},
               keeper[3] = {0.05, 0.20, 0.90}, field[3] = {0.02, 0.50, 0.06},
               line[3] = {0.95, 0.95, 0.95}, body[3] = {0.30, 0.30, 0.33},
               feet[3] = {0.18, 0.18, 0.20};
  const std::initializer_list<double> any_face = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5,
                                                  0.6, 0.7, 0.8, 0.9, 1.0};
  const ColorTable normal(shipped("ideal.yaml"));
  for (const Profile& p : {kUniform, kBright, kSpot}) {
    expect_covered(normal, 0, ball, p, any_face, kSpotBall, "default ball");
    expect_covered(normal, 1, goal, p, any_face, kSpotGoal, "default goal");
    expect_covered(normal, 2, keeper, p, any_face, kSpotGoal, "default keeper");
    expect_covered(normal, 3, field, p, {kGroundF}, 0.56, "default field");  // see README
    expect_covered(normal, 4, line, p, {kGroundF}, kSpotGround, "default line");
  }
  const ColorTable dim(shipped("ideal_dim.yaml"));
  expect_covered(dim, 0, ball, kDim, any_face, 1.0, "dim ball");
  expect_covered(dim, 1, goal, kDim, any_face, 1.0, "dim goal");
  expect_covered(dim, 2, keeper, kDim, any_face, 1.0, "dim keeper");
  expect_covered(dim, 3, field, kDim, {kGroundF}, 1.0, "dim field");
  expect_covered(dim, 4, line, kDim, {kGroundF}, 1.0, "dim line");
  // The unlit background and the kicker's grey links belong to no class.
  const cv::Vec3b sky(140, 153, 166);
  EXPECT_EQ(normal.classify(sky[0], sky[1], sky[2]), 0u);
  EXPECT_EQ(dim.classify(sky[0], sky[1], sky[2]), 0u);
  for (const double* grey : {body, feet})
    for (double f : any_face) {
      for (const Profile& p : {kUniform, kBright, kSpot}) {
        const cv::Vec3b c = lit(grey, p.ambient, p.diffuse, f, 1.0);
        EXPECT_EQ(normal.classify(c[0], c[1], c[2]) & 0xFFFFu, 0u) << "strict bit on a grey link";
      }
      const cv::Vec3b c = lit(grey, kDim.ambient, kDim.diffuse, f, 1.0);
      EXPECT_EQ(dim.classify(c[0], c[1], c[2]), 0u) << "grey link classified in dim light";
    }
}

}  // namespace
}  // namespace spotkick::vision
