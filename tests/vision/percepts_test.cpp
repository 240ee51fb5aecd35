#include "vision/percepts.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace spotkick::vision {
namespace {

TEST(Percepts, PostFootAndAxisConvertIntoEachOther) {
  const double r = 0.05;
  const Eigen::Vector2d axis(4.55, 1.35);
  for (const Eigen::Vector2d& viewer : {Eigen::Vector2d(3.0, 0.0), Eigen::Vector2d(2.0, 1.35),
                                        Eigen::Vector2d(4.0, -2.0), Eigen::Vector2d(6.0, 1.0)}) {
    const Eigen::Vector2d foot = post_foot_from_axis(axis, r, viewer);
    EXPECT_NEAR((foot - axis).norm(), r, 1e-12);
    // The foot is the base point nearest the viewer: closer than the axis by exactly r.
    EXPECT_NEAR((viewer - axis).norm() - (viewer - foot).norm(), r, 1e-12);
    EXPECT_NEAR((post_axis_from_foot(foot, r, viewer) - axis).norm(), 0.0, 1e-12);
  }
  // Straight in front: the foot is on the goal line (axis x minus r).
  const Eigen::Vector2d front = post_foot_from_axis(axis, r, Eigen::Vector2d(2.0, 1.35));
  EXPECT_NEAR(front.x(), 4.50, 1e-12);
  EXPECT_NEAR(front.y(), 1.35, 1e-12);
  // A viewer inside the post has no nearest point: the axis is returned, not NaN.
  EXPECT_EQ(post_foot_from_axis(axis, r, axis), axis);
  EXPECT_EQ(post_axis_from_foot(axis, r, axis), axis);
}

}  // namespace
}  // namespace spotkick::vision
