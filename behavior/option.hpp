// A behaviour option: the child machine that runs while its top-level automaton state is
// active (B-Human style, one option per file). Options keep no static state; a test can
// enter one, put it in any child state and tick it.
#pragma once

#include <string>

#include "behavior/behavior_types.hpp"
#include "behavior/child_machine.hpp"
#include "behavior/world_belief.hpp"

namespace spotkick::behavior {

struct OptionContext {
  const BehaviorInput& in;
  WorldBelief& belief;
  const BehaviorParams& params;
  const FieldInfo& field;
};

struct OptionOutput {
  robot::MotionRequest motion;
  robot::HeadRequest head;
  bool looking_at_ball = true;  ///< a frame without the ball counts as "lost" only then
};

class Option : public ChildMachine {
 public:
  using ChildMachine::ChildMachine;
  virtual ~Option() = default;

  /// Called when the top-level state becomes active.
  virtual void enter(const OptionContext& ctx) { restart(ctx.in.time_s); }
  /// One control tick.
  virtual OptionOutput tick(OptionContext& ctx) = 0;
};

/// Head angles that look at a field point at height Z_M from a camera CAMERA_HEIGHT_M up
/// (BehaviorParams::camera_height_m, from the robot model).
robot::HeadRequest look_at(const WorldBelief& belief, const Eigen::Vector2d& field_point,
                           double z_m, double camera_height_m);
/// Head angles that look at the believed ball.
robot::HeadRequest look_at_ball(const WorldBelief& belief, const FieldInfo& field,
                                double camera_height_m);
/// The search sweep at T_S into the search: pan +-1.5 rad every 4 s, tilt alternating
/// between a far and a near row every 2 s.
robot::HeadRequest scan_head(double t_s);
robot::MotionRequest stand();
robot::MotionRequest walk(const robot::WalkRequest& w);

}  // namespace spotkick::behavior
