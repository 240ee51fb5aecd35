#include "sim/kicker_policy.hpp"

#include <map>
#include <mutex>

#include "behavior/penalty_behavior.hpp"
#include "sim/episode.hpp"

namespace spotkick::sim {

namespace {

// The paper's automaton behaviour on the model's table.
class AutomatonPolicy : public KickerPolicy {
 public:
  explicit AutomatonPolicy(const EpisodeModel& m) : behavior_(m.automaton, field_info_of(m.scenario)) {}
  behavior::BehaviorOutput tick(const behavior::BehaviorInput& in) override { return behavior_.tick(in); }

 private:
  behavior::PenaltyBehavior behavior_;
};

struct Registry {
  std::mutex mutex;
  std::map<std::string, KickerPolicyFactory> factories = {
      {"automaton",
       [](const EpisodeModel& m, std::uint64_t) { return std::make_unique<AutomatonPolicy>(m); }}};
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

behavior::FieldInfo field_info_of(const Scenario& s) {
  behavior::FieldInfo f;
  f.goal_line_x_m = s.goal_line_x();
  f.goal_half_width_m = 0.5 * s.goal.width_m;
  f.post_radius_m = 0.5 * s.goal.post_diameter_m;
  f.ball_radius_m = s.ball.radius_m;
  return f;
}

void register_kicker_policy(const std::string& name, KickerPolicyFactory factory) {
  std::lock_guard<std::mutex> lock(registry().mutex);
  registry().factories[name] = std::move(factory);
}

KickerPolicyFactory find_kicker_policy(const std::string& name) {
  std::lock_guard<std::mutex> lock(registry().mutex);
  const auto it = registry().factories.find(name);
  return it == registry().factories.end() ? KickerPolicyFactory{} : it->second;
}

std::vector<std::string> kicker_policy_names() {
  std::lock_guard<std::mutex> lock(registry().mutex);
  std::vector<std::string> names;
  for (const auto& [name, f] : registry().factories) names.push_back(name);
  return names;
}

}  // namespace spotkick::sim
