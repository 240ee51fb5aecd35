#include "sim/episode/keeper_agent_policy.hpp"

#include <optional>

#include "behavior/automaton.hpp"
#include "behavior/keeper/keeper_behavior.hpp"
#include "behavior/keeper/keeper_params.hpp"

namespace spotkick::sim {

namespace {

class AgentKeeper : public KeeperPolicy {
 public:
  explicit AgentKeeper(const KeeperDef& def)
      : def_(def),
        automaton_(behavior::Automaton::load(def.behavior_file)),
        params_(behavior::load_keeper_params(def.params_file)) {}

  double start_y_m() const override { return 0.0; }
  bool needs_camera() const override { return true; }
  const behavior::TraceEntry* last_trace() const override { return behavior_ ? &trace_ : nullptr; }

  KeeperCommand decide(const KeeperObservation& o) override {
    if (!behavior_) start(o);
    KeeperCommand c = command_;
    c.dive_to_y_m.reset();
    c.get_up = false;
    if (!o.frame) return c;  // between its camera ticks it keeps to the last decision
    behavior::KeeperInput in;
    in.time_s = o.time_s;
    in.frame = true;
    in.percepts = *o.frame;
    in.pose = o.pose;
    in.down = o.down;
    in.lying = o.lying;
    // It hears only that the play is over (a whistle), not how.
    in.signal = o.play_decided ? behavior::RefereeSignal::no_goal : behavior::RefereeSignal::none;
    const behavior::KeeperOutput out = behavior_->tick(in);
    trace_ = out.trace;
    command_.target_y_m = out.action.target_y_m;
    command_.max_speed_mps = out.action.max_speed_mps;
    command_.head = out.action.head;
    c = command_;
    if (out.action.dive) c.dive_to_y_m = out.action.dive_to_y_m;
    c.get_up = out.action.get_up;
    return c;
  }

 private:
  // The body's figures arrive with the first observation.
  void start(const KeeperObservation& o) {
    behavior::FieldInfo field;
    field.goal_line_x_m = o.goal_line_x_m;
    field.goal_half_width_m = o.goal_half_width_m;
    field.post_radius_m = o.post_radius_m;
    field.ball_radius_m = o.ball_radius_m;
    params_.body_reach_m = o.half_width_m + o.ball_radius_m;
    params_.side_speed_mps = o.side_speed_mps;
    params_.dive_speed_mps = o.dive_slide_mps;
    params_.dive_inner_m = o.dive_inner_m;
    params_.dive_cover_m = o.dive_cover_m;
    params_.dive_tip_s = o.dive_tip_s;
    params_.frame_period_s = 1.0 / def_.camera_rate_hz;
    params_.reach_y_m = o.reach_y_m;
    params_.camera_height_m = o.camera_height_m;
    behavior_.emplace(automaton_, field, params_);
  }

  KeeperDef def_;
  behavior::Automaton automaton_;
  behavior::KeeperParams params_;
  std::optional<behavior::KeeperBehavior> behavior_;
  KeeperCommand command_;
  behavior::TraceEntry trace_;
};

}  // namespace

std::unique_ptr<KeeperPolicy> make_agent_keeper(const KeeperDef& def, Rng) {
  return std::make_unique<AgentKeeper>(def);
}

void check_agent_keeper_files(const KeeperDef& def) {
  const behavior::Automaton automaton = behavior::Automaton::load(def.behavior_file);
  const behavior::KeeperBehavior check(automaton, behavior::FieldInfo{},
                                       behavior::load_keeper_params(def.params_file));
}

}  // namespace spotkick::sim
