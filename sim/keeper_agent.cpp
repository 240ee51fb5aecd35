#include "sim/keeper_agent.hpp"

#include <cmath>

namespace spotkick::sim {

KeeperAgent::KeeperAgent(const Scenario& s)
    : def_(s.keeper), line_x_(s.goal_line_x() - 0.5 * s.keeper.depth_m) {}

Eigen::Isometry3d KeeperAgent::pose_at(double t) const {
  double y = def_.y_m;
  if (def_.script == KeeperScript::sway)
    y += def_.amplitude_m * std::sin(2.0 * M_PI * t / def_.period_s + def_.phase_rad);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(line_x_, y, 0.0);
  pose.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return pose;
}

}  // namespace spotkick::sim
