#include "common/angles.hpp"

#include <gtest/gtest.h>

namespace spotkick {
namespace {

TEST(Angles, WrapAngleLandsInMinusPiToPiAndKeepsTheDirection) {
  for (double a = -50.0; a <= 50.0; a += 0.37) {
    const double w = wrap_angle(a);
    EXPECT_LE(std::abs(w), M_PI + 1e-15) << a;
    // Same direction: cos and sin agree with the unwrapped angle.
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-12) << a;
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-12) << a;
  }
  EXPECT_DOUBLE_EQ(wrap_angle(3 * M_PI / 2), -M_PI / 2);
  EXPECT_DOUBLE_EQ(wrap_angle(-3 * M_PI / 2), M_PI / 2);
}

TEST(Angles, CosineEaseIsSymmetricMonotoneAndClamped) {
  EXPECT_EQ(cosine_ease(0.0), 0.0);
  EXPECT_EQ(cosine_ease(1.0), 1.0);
  EXPECT_DOUBLE_EQ(cosine_ease(0.5), 0.5);
  EXPECT_EQ(cosine_ease(-0.3), 0.0);
  EXPECT_EQ(cosine_ease(1.7), 1.0);
  double last = 0.0;
  for (double s = 0.01; s <= 1.0; s += 0.01) {
    EXPECT_GT(cosine_ease(s), last);
    EXPECT_NEAR(cosine_ease(s) + cosine_ease(1.0 - s), 1.0, 1e-12);  // point symmetry
    last = cosine_ease(s);
  }
  // Zero velocity at both ends: the central difference vanishes to first order.
  const double h = 1e-4;
  EXPECT_LT(cosine_ease(h) / h, 1e-3);
  EXPECT_LT((1.0 - cosine_ease(1.0 - h)) / h, 1e-3);
}

}  // namespace
}  // namespace spotkick
