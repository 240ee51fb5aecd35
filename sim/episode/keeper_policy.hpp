// The seam between the keeper's senses and its body: a KeeperPolicy decides, every physics
// step, where along its goal line the keeper should stand or whether to dive now and where to.
// The body (sim/episode/keeper_agent.hpp) side-steps there with its own gait and plays the dive.
// Shipped, by name, the scripted references: "static", "sway", "random_walk", "track_ball",
// "dive" (see assets/scenarios/README.md for their keys). A scripted policy is given the
// true ball and applies its own sensor model (delay, noise); it is a controlled reference,
// not an agent. A scenario picks one with `keeper: {policy: NAME}` (or the older `script:`);
// other policies are registered by name (register_keeper_policy) before the model is loaded.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/rng.hpp"
#include "sim/episode/scenario.hpp"

namespace spotkick::sim {

/// What the keeper's policy is given each physics step (field frame).
struct KeeperObservation {
  double time_s = 0.0;  ///< the time at the end of this step
  Eigen::Vector3d ball_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d ball_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector2d kicker_xy = Eigen::Vector2d::Zero();  ///< the kicker's ground position
  double keeper_y_m = 0.0;                              ///< its own position along the goal line
  double reach_y_m = 0.0;  ///< it may stand within +- this of the goal's centre
  double goal_line_x_m = 0.0;
  Eigen::Vector2d spot = Eigen::Vector2d::Zero();  ///< the penalty spot
};

struct KeeperCommand {
  double target_y_m = 0.0;                                         ///< side-step toward this y
  double max_speed_mps = std::numeric_limits<double>::infinity();  ///< capped by the gait's
  std::optional<double> dive_to_y_m =
      std::nullopt;  ///< dive now toward this y (the body dives once)
};

class KeeperPolicy {
 public:
  virtual ~KeeperPolicy() = default;
  /// Where the keeper stands when the episode starts.
  virtual double start_y_m() const = 0;
  virtual KeeperCommand decide(const KeeperObservation& obs) = 0;
};

/// Makes a policy from the scenario's keeper section and the episode's keeper stream.
using KeeperPolicyFactory =
    std::function<std::unique_ptr<KeeperPolicy>(const KeeperDef& def, Rng rng)>;

/// Registers FACTORY under NAME (replacing one of that name); thread-safe.
void register_keeper_policy(const std::string& name, KeeperPolicyFactory factory);
/// The factory of NAME, or an empty function.
KeeperPolicyFactory find_keeper_policy(const std::string& name);
/// Registered names, sorted.
std::vector<std::string> keeper_policy_names();

}  // namespace spotkick::sim
