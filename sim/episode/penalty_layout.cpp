#include "sim/episode/penalty_layout.hpp"

#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "robot/figure_bounds.hpp"
#include "robot/gait_player.hpp"
#include "robot/kinematics.hpp"
#include "sim/episode/keeper_agent.hpp"

namespace spotkick::sim {

namespace {

// Whether a ball of RADIUS at P (ground plane) overlaps BOX's footprint.
bool overlaps(const Eigen::AlignedBox3d& box, const Eigen::Vector2d& p, double radius) {
  const double dx = std::max({box.min().x() - p.x(), 0.0, p.x() - box.max().x()});
  const double dy = std::max({box.min().y() - p.y(), 0.0, p.y() - box.max().y()});
  return std::hypot(dx, dy) < radius;
}

std::string at(const Eigen::Vector2d& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f)", p.x(), p.y());
  return buf;
}

}  // namespace

void check_penalty_layout(const Scenario& s, const robot::RobotModel& robot,
                          const robot::MotionLibrary& motions) {
  const auto fail = [&](const std::string& section, const std::string& key,
                        const std::string& msg) {
    throw_input_error(s.file, s.section_line(section), key, msg);
  };
  const Eigen::Vector2d ball = s.ball.spot;
  const double r = s.ball.radius_m, gx = s.goal_line_x();
  // The posts stand behind the line, so a ball wholly in front of it is clear of them too.
  if (ball.x() + r > gx) {
    char line[64];
    std::snprintf(line, sizeof line, "%.3f", gx);
    fail("ball", "ball.spot",
         "the ball at " + at(ball) + " is not wholly in front of the goal line x = " + line +
             " (in the goal or its posts)");
  }
  const robot::Pose2& k = s.kicker.start;
  if (k.x > gx && std::abs(k.y) < 0.5 * s.goal.width_m + s.goal.post_diameter_m)
    fail("kicker", "kicker.start", "the kicker starts inside the goal at " + at({k.x, k.y}));
  const robot::GaitPlayer standing(robot, s.kicker.gait, k, Rng(0), &motions);
  const Eigen::AlignedBox3d kicker_box = robot::visual_bounds(
      robot, robot::forward_kinematics(robot, standing.joint_angles(), standing.world_from_root()));
  if (overlaps(kicker_box, ball, r))
    fail("kicker", "kicker.start",
         "the kicker at " + at({k.x, k.y}) + " stands on the ball at " + at(ball));
  const KeeperAgent keeper(s, robot, motions, Rng(0));
  if (keeper.present() && overlaps(robot::visual_bounds(robot, keeper.links()), ball, r))
    fail("keeper", "keeper.y_m",
         "the keeper at " + at({gx, s.keeper.y_m}) + " stands on the ball at " + at(ball));
}

}  // namespace spotkick::sim
