// The scripted goalkeeper: where its figure stands each physics step. Scripts: `static`
// (at y_m on the goal line) and `sway` (y = y_m + amplitude * sin(2 pi t / period + phase)).
// The keeper stays on its goal line, as the rules require until the kick.
#pragma once

#include <Eigen/Geometry>

#include "sim/scenario.hpp"

namespace spotkick::sim {

class KeeperAgent {
 public:
  explicit KeeperAgent(const Scenario& scenario);

  /// The figure's ground pose (centre of its feet, facing the field) at time T_S.
  Eigen::Isometry3d pose_at(double t_s) const;
  bool present() const { return def_.script != KeeperScript::none; }
  const KeeperDef& def() const { return def_; }

 private:
  KeeperDef def_;
  double line_x_;
};

}  // namespace spotkick::sim
