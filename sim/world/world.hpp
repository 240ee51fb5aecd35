// The Bullet world of one episode: field plane, goal (posts, crossbar, net), the dynamic
// ball, and kinematic bodies for every link with collision shapes of the two humanoids: the
// kicker and the keeper (the same model). The only file that includes Bullet's headers is
// world.cpp, and this target depends on no other part of sim/. Build one per episode (Debian's
// Bullet has no thread support; episodes run on separate threads).
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "robot/robot_model.hpp"
#include "sim/world/pitch.hpp"

namespace spotkick::sim {

struct BallState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

class World {
 public:
  /// Builds the world with the ball resting on its spot, the kicker's links at KICKER_LINKS
  /// and the keeper's at KEEPER_LINKS (both from forward kinematics of MODEL; no keeper when
  /// KEEPER_LINKS is empty).
  World(const FieldDef& field, const GoalDef& goal, const BallDef& ball,
        const robot::RobotModel& model, const std::vector<Eigen::Isometry3d>& kicker_links,
        const std::vector<Eigen::Isometry3d>& keeper_links);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Where the kinematic bodies must be at the end of the next step; Bullet derives their
  /// velocities from the change, once per step() call.
  void set_kicker_links(const std::vector<Eigen::Isometry3d>& world_from_link);
  void set_keeper_links(const std::vector<Eigen::Isometry3d>& world_from_link);
  /// One Bullet substep: stepSimulation(dt, 1, dt).
  void step(double dt);

  BallState ball() const;
  /// Places the ball (tests, scripted set-ups).
  void set_ball(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                const Eigen::Vector3d& angular_velocity = Eigen::Vector3d::Zero());
  /// Contacts of the ball during the last step.
  bool ball_touched_keeper() const { return touched_keeper_; }
  bool ball_touched_kicker() const { return touched_kicker_; }

 private:
  struct Bullet;                   // Bullet objects, kept out of this header
  void resist_rolling(double dt);  // isotropic rolling resistance (world.cpp says why)
  std::unique_ptr<Bullet> bt_;
  double rolling_friction_m_ = 0.0, ball_radius_m_ = 0.0;
  bool touched_keeper_ = false;
  bool touched_kicker_ = false;
};

}  // namespace spotkick::sim
