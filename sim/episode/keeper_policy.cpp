#include "sim/episode/keeper_policy.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "sim/episode/keeper_agent_policy.hpp"
#include "sim/episode/named_registry.hpp"
#include "sim/episode/referee.hpp"

namespace spotkick::sim {

namespace {

class StaticPolicy : public KeeperPolicy {
 public:
  explicit StaticPolicy(const KeeperDef& d) : def_(d) {}
  double start_y_m() const override { return def_.y_m; }
  KeeperCommand decide(const KeeperObservation&) override { return {def_.y_m}; }

 protected:
  KeeperDef def_;
};

class SwayPolicy : public StaticPolicy {
 public:
  using StaticPolicy::StaticPolicy;
  double start_y_m() const override {
    return def_.y_m + def_.amplitude_m * std::sin(def_.phase_rad);
  }
  KeeperCommand decide(const KeeperObservation& o) override {
    return {def_.y_m +
            def_.amplitude_m * std::sin(2.0 * M_PI * o.time_s / def_.period_s + def_.phase_rad)};
  }
};

// A new target within +- amplitude_m of y_m every period_s, walked to at speed_mps.
class RandomWalkPolicy : public StaticPolicy {
 public:
  RandomWalkPolicy(const KeeperDef& d, Rng rng) : StaticPolicy(d), rng_(rng), target_(d.y_m) {}
  KeeperCommand decide(const KeeperObservation& o) override {
    if (o.time_s >= next_pick_s_) {
      target_ = def_.y_m + rng_.uniform(-def_.amplitude_m, def_.amplitude_m);
      next_pick_s_ = o.time_s + def_.period_s;
    }
    return {target_, def_.speed_mps};
  }

 private:
  Rng rng_;
  double target_, next_pick_s_ = 0.0;
};

// Follows the ball's y as seen reaction_delay_s ago, with Gaussian noise of noise_m.
class TrackBallPolicy : public StaticPolicy {
 public:
  TrackBallPolicy(const KeeperDef& d, Rng rng) : StaticPolicy(d), rng_(rng) {}
  KeeperCommand decide(const KeeperObservation& o) override {
    seen_.push_back({o.time_s, o.ball_position.y()});
    // The newest observation at least reaction_delay_s old is what the keeper "sees".
    while (seen_.size() > 1 && seen_[1].first <= o.time_s - def_.reaction_delay_s)
      seen_.pop_front();
    const double y =
        std::clamp(seen_.front().second + def_.noise_m * rng_.normal(), -o.reach_y_m, o.reach_y_m);
    return {y, def_.max_speed_mps};
  }

 private:
  Rng rng_;
  std::deque<std::pair<double, double>> seen_;  // (time, ball y)
};

// Stands at y_m; reaction_delay_s (+- the seeded jitter) after the ball comes into play it
// dives toward the straight-line prediction of where the ball crosses the goal line.
class DivePolicy : public StaticPolicy {
 public:
  DivePolicy(const KeeperDef& d, Rng rng) : StaticPolicy(d), delay_s_(d.reaction_delay_s) {
    if (d.reaction_jitter_s > 0)
      delay_s_ = std::max(0.0, d.reaction_delay_s + d.reaction_jitter_s * rng.normal());
  }
  KeeperCommand decide(const KeeperObservation& o) override {
    KeeperCommand c{def_.y_m};
    if (!in_play_since_ && ball_in_play(o.ball_position.head<2>(), o.spot))
      in_play_since_ = o.time_s;
    if (dived_ || !in_play_since_ || o.time_s - *in_play_since_ < delay_s_) return c;
    const Eigen::Vector3d& p = o.ball_position;
    const Eigen::Vector3d& v = o.ball_velocity;
    const double y_cross = v.x() > 0.1 ? p.y() + v.y() / v.x() * (o.goal_line_x_m - p.x()) : p.y();
    c.dive_to_y_m = std::clamp(y_cross, -o.reach_y_m, o.reach_y_m);
    dived_ = true;
    return c;
  }

 private:
  double delay_s_;
  std::optional<double> in_play_since_;
  bool dived_ = false;
};

template <typename P>
KeeperPolicyFactory with_rng() {
  return [](const KeeperDef& d, Rng rng) { return std::make_unique<P>(d, rng); };
}

NamedRegistry<KeeperPolicyFactory>& registry() {
  static NamedRegistry<KeeperPolicyFactory> r(
      {{"static", [](const KeeperDef& d, Rng) { return std::make_unique<StaticPolicy>(d); }},
       {"sway", [](const KeeperDef& d, Rng) { return std::make_unique<SwayPolicy>(d); }},
       {"random_walk", with_rng<RandomWalkPolicy>()},
       {"track_ball", with_rng<TrackBallPolicy>()},
       {"dive", with_rng<DivePolicy>()},
       {"agent", make_agent_keeper}});
  return r;
}

}  // namespace

void register_keeper_policy(const std::string& name, KeeperPolicyFactory factory) {
  registry().add(name, std::move(factory));
}

KeeperPolicyFactory find_keeper_policy(const std::string& name) { return registry().find(name); }

std::vector<std::string> keeper_policy_names() { return registry().names(); }

}  // namespace spotkick::sim
