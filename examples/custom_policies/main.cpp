// Policies written outside spotkick, registered by name and chosen by scenario keys:
//  - kicker `far_post`: walk to a point behind the ball on the line to the far post (the post
//    on the other side of the goal from where the kicker stands), face the post, kick;
//  - keeper `mirror`: stand on the goal line at the kicker's y mirrored (-y).
// Runs EPISODES episodes through the library's Episode and prints each outcome, then the same
// scenario as a batch (spotkick's own batch runner: episodes.jsonl with provenance, resumable)
// into custom_policies_batch/.
#include <spotkick/spotkick.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>

namespace {

double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

class FarPostStriker : public spotkick::KickerPolicy {
 public:
  spotkick::behavior::BehaviorOutput tick(const spotkick::behavior::BehaviorInput& in) override {
    spotkick::behavior::BehaviorOutput out;
    out.head.tilt_rad = 0.6;  // look down at the ground in front
    const auto& pose = in.odometry;
    if (in.signal != spotkick::behavior::RefereeSignal::none || in.kicks_done > 0 || in.kicking)
      return state(out, "done");
    if (in.percepts.ball.status == spotkick::vision::SeenStatus::seen) {
      // The ball in the field frame, from the robot frame and the odometry.
      const Eigen::Vector2d b = in.percepts.ball.position_m;
      ball_ = Eigen::Vector2d(pose.x + std::cos(pose.yaw) * b.x() - std::sin(pose.yaw) * b.y(),
                              pose.y + std::sin(pose.yaw) * b.x() + std::cos(pose.yaw) * b.y());
      seen_ = true;
    }
    if (!seen_) {
      out.motion.kind = spotkick::robot::MotionRequest::Kind::walk;
      out.motion.walk.omega_radps = 0.4;
      return state(out, "search");
    }
    const Eigen::Vector2d post(4.5, pose.y >= 0 ? -1.0 : 1.0);  // inside the far post
    const Eigen::Vector2d dir = (post - ball_).normalized();
    // Stand so that the right foot (4.5 cm right of centre) is 14 cm behind the ball.
    const Eigen::Vector2d left(-dir.y(), dir.x());
    const Eigen::Vector2d spot = ball_ - 0.14 * dir + 0.045 * left;
    const Eigen::Vector2d err = spot - Eigen::Vector2d(pose.x, pose.y);
    const double yaw_err = wrap(std::atan2(dir.y(), dir.x()) - pose.yaw);
    if (err.norm() < 0.02 && std::abs(yaw_err) < 0.06 && in.velocity.norm() < 1e-3) {
      out.motion.kind = spotkick::robot::MotionRequest::Kind::kick;
      return state(out, "kick");
    }
    // Walk there in the robot frame, turning toward the post on the way.
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    out.motion.kind = spotkick::robot::MotionRequest::Kind::walk;
    out.motion.walk.vx_mps = std::clamp(1.5 * (c * err.x() + s * err.y()), -0.1, 0.2);
    out.motion.walk.vy_mps = std::clamp(1.5 * (-s * err.x() + c * err.y()), -0.1, 0.1);
    out.motion.walk.omega_radps = std::clamp(1.5 * yaw_err, -0.5, 0.5);
    return state(out, "approach");
  }

 private:
  spotkick::behavior::BehaviorOutput& state(spotkick::behavior::BehaviorOutput& out,
                                            const char* name) {
    out.trace.state_path = std::string("far_post/") + name;
    out.trace.target = ball_;
    return out;
  }
  Eigen::Vector2d ball_ = Eigen::Vector2d::Zero();
  bool seen_ = false;
};

class MirrorKeeper : public spotkick::KeeperPolicy {
 public:
  double start_y_m() const override { return 0.0; }
  spotkick::KeeperCommand decide(const spotkick::KeeperObservation& o) override {
    return {std::clamp(-o.kicker_xy.y(), -o.reach_y_m, o.reach_y_m)};
  }
};

}  // namespace

int main(int argc, char** argv) {
  const int episodes = argc > 1 ? std::atoi(argv[1]) : 20;
  spotkick::register_kicker_policy("far_post", [](const spotkick::EpisodeModel&, std::uint64_t) {
    return std::make_unique<FarPostStriker>();
  });
  spotkick::register_keeper_policy("mirror", [](const spotkick::sim::KeeperDef&, spotkick::Rng) {
    return std::make_unique<MirrorKeeper>();
  });
  // A scenario of our own: the shipped field with both our policies, and the oracle percepts
  // so that it runs without rendering.
  const std::string scenario = "custom_policies_scenario.yaml";
  std::ofstream(scenario)
      << "name: custom_far_post\nkicker: {policy: far_post}\nkeeper: {policy: mirror}\n"
         "perception: {source: oracle}\ntime_limit_s: 40\n";
  try {
    const spotkick::EpisodeModel model = spotkick::EpisodeModel::load(scenario);
    std::map<std::string, int> counts;
    for (int i = 0; i < episodes; ++i) {
      spotkick::Episode ep(model, 1000 + i);
      while (!ep.done()) ep.step();
      const spotkick::EpisodeResult& r = ep.result();
      ++counts[spotkick::to_string(r.outcome)];
      std::printf("episode %2d seed %d: %-7s after %5.2f s, final state %s\n", i, 1000 + i,
                  spotkick::to_string(r.outcome).c_str(), r.sim_time_s, r.final_state.c_str());
    }
    std::printf("outcomes:");
    for (const auto& [name, n] : counts) std::printf(" %s %d", name.c_str(), n);
    std::printf("\n");
    spotkick::sim::BatchOptions batch;
    batch.scenario_files = {scenario};
    batch.episodes = episodes;
    batch.jobs = 2;
    batch.out_dir = "custom_policies_batch";
    const spotkick::sim::BatchReport report = spotkick::run_batch(batch);
    std::printf("batch: %lld episodes run, %lld already there, into %s/episodes.jsonl\n",
                report.ran, report.skipped, batch.out_dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "custom_policies: %s\n", e.what());
    return 2;
  }
  return 0;
}
