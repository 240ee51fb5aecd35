#include "sim/episode/kicker_policy.hpp"

#include "behavior/penalty_behavior.hpp"
#include "sim/episode/episode.hpp"
#include "sim/episode/named_registry.hpp"

namespace spotkick::sim {

namespace {

// The paper's automaton behaviour on the model's table.
class AutomatonPolicy : public KickerPolicy {
 public:
  explicit AutomatonPolicy(const EpisodeModel& m)
      : behavior_(m.automaton, field_info_of(m.scenario), m.behavior_params) {}
  behavior::BehaviorOutput tick(const behavior::BehaviorInput& in) override {
    return behavior_.tick(in);
  }

 private:
  behavior::PenaltyBehavior behavior_;
};

NamedRegistry<KickerPolicyFactory>& registry() {
  static NamedRegistry<KickerPolicyFactory> r(
      {{"automaton", [](const EpisodeModel& m, std::uint64_t) {
          return std::make_unique<AutomatonPolicy>(m);
        }}});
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
  registry().add(name, std::move(factory));
}

KickerPolicyFactory find_kicker_policy(const std::string& name) { return registry().find(name); }

std::vector<std::string> kicker_policy_names() { return registry().names(); }

}  // namespace spotkick::sim
