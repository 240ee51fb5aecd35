// The seam between the kicker's senses and its body: a KickerPolicy decides, once per control
// tick, the motion and head requests from what the robot can sense (percepts, its own
// odometry and gait state, the referee's signal; never the world's ground truth). Shipped,
// by name: "automaton", the paper's automaton (formula 4) with one option per state, run on
// the scenario's behaviour table. A scenario picks one with `kicker: {policy: NAME}`; other
// policies are registered by name (register_kicker_policy) before the model is loaded.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "behavior/behavior_types.hpp"

namespace spotkick::sim {

struct EpisodeModel;

class KickerPolicy {
 public:
  virtual ~KickerPolicy() = default;
  /// One control tick; the output's trace names the state path shown in traces and results.
  virtual behavior::BehaviorOutput tick(const behavior::BehaviorInput& in) = 0;
};

/// Makes a policy for one episode of MODEL with SEED.
using KickerPolicyFactory =
    std::function<std::unique_ptr<KickerPolicy>(const EpisodeModel& model, std::uint64_t seed)>;

/// Registers FACTORY under NAME (replacing one of that name); thread-safe.
void register_kicker_policy(const std::string& name, KickerPolicyFactory factory);
/// The factory of NAME, or an empty function.
KickerPolicyFactory find_kicker_policy(const std::string& name);
/// Registered names, sorted.
std::vector<std::string> kicker_policy_names();

/// The field as the behaviour knows it, from the scenario (goal line, posts, ball size).
behavior::FieldInfo field_info_of(const struct Scenario& scenario);

}  // namespace spotkick::sim
