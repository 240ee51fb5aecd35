// Quantisation against an independent reference: integer arithmetic for intensity and
// saturation, long double for hue, with the few exact ties (where double rounding may go
// either way) accepted on both sides.
#include "vision/hsi.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

namespace spotkick::vision {
namespace {

struct Expected {
  int h = 0, s = 0, i = 0;
  bool h_tie = false, s_tie = false;  // the exact value sits on a rounding boundary
};

// floor(I + 0.5) = floor((2 sum + 3) / 6); s8 = floor((511 sum - 1530 min) / (2 sum)).
Expected reference(int r, int g, int b) {
  Expected e;
  const long sum = r + g + b;
  const long mn = std::min({r, g, b});
  e.i = static_cast<int>((2 * sum + 3) / 6);
  if (sum > 0) {
    const long num = 511 * sum - 1530 * mn, den = 2 * sum;
    e.s = static_cast<int>(num / den);
    e.s_tie = num % den == 0;
  }
  const long double pi = 3.141592653589793238462643383279502884L;
  long double h = std::atan2(std::sqrt(3.0L) * (g - b), static_cast<long double>(2 * r - g - b));
  if (h < 0) h += 2 * pi;
  const long double turns = h * 256 / (2 * pi);
  e.h = static_cast<int>(std::floor(turns)) % 256;
  e.h_tie = std::abs(turns - std::round(turns)) < 1e-9L;
  return e;
}

// Checks one colour against the reference, allowing the lower neighbour only at a tie.
void expect_matches_reference(int r, int g, int b) {
  const Hsi8 q = quantize_hsi(r, g, b);
  const Expected e = reference(r, g, b);
  ASSERT_EQ(q.i, e.i) << r << "," << g << "," << b;
  if (e.s_tie)
    ASSERT_TRUE(q.s == e.s || q.s == e.s - 1) << r << "," << g << "," << b;
  else
    ASSERT_EQ(q.s, e.s) << r << "," << g << "," << b;
  if (e.h_tie) {  // on a bin edge: either neighbouring bin
    ASSERT_TRUE(q.h == e.h || q.h == ((e.h + 255) % 256) || q.h == ((e.h + 1) % 256))
        << r << "," << g << "," << b;
  } else {
    ASSERT_EQ(q.h, e.h) << r << "," << g << "," << b;
  }
}

TEST(QuantizeHsi, BlackWhiteAndGreysHaveNoHueNorSaturation) {
  for (int k = 0; k < 256; ++k) {
    const Hsi8 q = quantize_hsi(k, k, k);
    EXPECT_EQ(q.h, 0) << k;  // atan2(0, 0) = 0
    EXPECT_EQ(q.s, 0) << k;  // min = I, and S = 0 when I = 0
    EXPECT_EQ(q.i, k) << k;
  }
}

TEST(QuantizeHsi, PrimariesAndSecondariesSitAtSixthsOfATurn) {
  // Hue = k/6 turn: 256 k / 6 = 0, 42.67, 85.33, 128, 170.67, 213.33 -> floor.
  struct Case {
    int r, g, b, h, i;
  };
  const Case cases[] = {{255, 0, 0, 0, 85},      {255, 255, 0, 42, 170}, {0, 255, 0, 85, 85},
                        {0, 255, 255, 128, 170}, {0, 0, 255, 170, 85},   {255, 0, 255, 213, 170}};
  for (const Case& c : cases) {
    const Hsi8 q = quantize_hsi(c.r, c.g, c.b);
    EXPECT_EQ(q.h, c.h) << c.r << "," << c.g << "," << c.b;
    EXPECT_EQ(q.s, 255);  // min channel 0
    EXPECT_EQ(q.i, c.i);
  }
}

TEST(QuantizeHsi, HueWrapsThroughZero) {
  // Just below red (B > G) is the last bin, just above it the first.
  EXPECT_EQ(quantize_hsi(255, 0, 1).h, 255);
  EXPECT_EQ(quantize_hsi(255, 1, 0).h, 0);
  EXPECT_EQ(quantize_hsi(200, 100, 101).h, 255);
}

TEST(QuantizeHsi, TinyIntensityRoundsToZeroButIsFullySaturated) {
  // I = 1/3: i8 = floor(0.833) = 0, S = 1 - 0 / (1/3) = 1.
  const Hsi8 q = quantize_hsi(1, 0, 0);
  EXPECT_EQ(q.i, 0);
  EXPECT_EQ(q.s, 255);
  EXPECT_EQ(q.h, 0);
  EXPECT_EQ(quantize_hsi(0, 0, 1).h, 170);
  EXPECT_EQ(quantize_hsi(1, 1, 0).i, 1);  // I = 2/3 rounds up
}

TEST(QuantizeHsi, MixedColoursMatchTheReference) {
  // (200, 100, 50): I = 116.67 -> 117; S = 1 - 50/116.67 = 0.5714 -> 145.7 -> 146.
  const Hsi8 q = quantize_hsi(200, 100, 50);
  EXPECT_EQ(q.i, 117);
  EXPECT_EQ(q.s, 146);
  expect_matches_reference(200, 100, 50);
  expect_matches_reference(10, 200, 30);
  expect_matches_reference(90, 91, 250);
}

TEST(QuantizeHsi, EveryColourOnACoarseGridAndARandomSampleMatchesTheReference) {
  for (int r = 0; r < 256; r += 5)
    for (int g = 0; g < 256; g += 3)
      for (int b = 0; b < 256; b += 1) expect_matches_reference(r, g, b);
  std::mt19937 rng(12345);
  for (int k = 0; k < 300000; ++k) {
    const std::uint32_t v = rng();
    expect_matches_reference(v & 255, (v >> 8) & 255, (v >> 16) & 255);
  }
}

TEST(IsChromatic, Formula2IsAStrictInequality) {
  // a = 0.5, i8 = 254: threshold 255 - 127 = 128.
  Hsi8 q;
  q.i = 254;
  q.s = 128;
  EXPECT_FALSE(is_chromatic(q, 0.5));
  q.s = 129;
  EXPECT_TRUE(is_chromatic(q, 0.5));
  q.i = 0;
  q.s = 255;  // threshold 255 at zero intensity: never chromatic
  EXPECT_FALSE(is_chromatic(q, 0.5));
}

// The table-driven quantiser is the reference function itself, on every colour.
TEST(HsiLut, EqualsQuantizeHsiOnEveryColour) {
  const HsiLut& lut = HsiLut::instance();
  EXPECT_EQ(&lut, &HsiLut::instance());  // one shared instance
  long bad = 0;
  for (int r = 0; r < 256; ++r)
    for (int g = 0; g < 256; ++g)
      for (int b = 0; b < 256; ++b) {
        const Hsi8 want = quantize_hsi(r, g, b), got = lut.quantize(r, g, b);
        bad += want.h != got.h || want.s != got.s || want.i != got.i;
      }
  EXPECT_EQ(bad, 0);
}

}  // namespace
}  // namespace spotkick::vision
