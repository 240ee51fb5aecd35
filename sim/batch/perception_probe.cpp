#include "sim/batch/perception_probe.hpp"

#include <cmath>

#include "common/rng.hpp"
#include "sim/episode/kicker_policy.hpp"
#include "sim/world/pitch.hpp"

namespace spotkick::sim {

namespace {

// Stands and holds the head at the placement's angles, or sweeps the pan about them.
class ProbePolicy : public KickerPolicy {
 public:
  ProbePolicy(double pan_rad, double tilt_rad, double sweep_radps)
      : pan_(pan_rad), tilt_(tilt_rad), sweep_(sweep_radps) {}
  behavior::BehaviorOutput tick(const behavior::BehaviorInput& in) override {
    behavior::BehaviorOutput out;
    out.head.tilt_rad = tilt_;
    out.head.pan_rad = pan_;
    if (sweep_ > 0) {
      // A triangle wave of +-0.35 rad: the head moves at the sweep rate all the time.
      const double period = 4.0 * 0.35 / sweep_;
      const double phase = std::fmod(in.time_s, period) / period;
      out.head.pan_rad = pan_ + 0.35 * (phase < 0.5 ? 4.0 * phase - 1.0 : 3.0 - 4.0 * phase);
    }
    out.trace.state_path = "probe";
    return out;
  }

 private:
  double pan_, tilt_, sweep_;
};

// Wholly inside the image: the centre at least MARGIN px in from every edge.
bool inside(const std::optional<Eigen::Vector2d>& px, const vision::CameraIntrinsics& k,
            double margin) {
  return px && px->x() >= margin - 0.5 && px->y() >= margin - 0.5 &&
         px->x() <= k.width - 0.5 - margin && px->y() <= k.height - 0.5 - margin;
}

}  // namespace

std::vector<ProbeFrame> probe_perception(const EpisodeModel& base, const ProbeOptions& o,
                                         EglContext& context) {
  EpisodeModel model = base;
  Scenario& s = model.scenario;
  s.kicker.start = robot::Pose2{0.0, 0.0, 0.0};  // the robot frame is the field frame
  const double camera_height = model.behavior_params.camera_height_m;
  const double hfov = 2.0 * std::atan(0.5 * s.camera.width / s.camera.intrinsics().fx);
  const double vfov = 2.0 * std::atan(0.5 * s.camera.height / s.camera.intrinsics().fy);
  Rng rng = Rng::split(o.seed, "perception_probe");
  std::vector<ProbeFrame> frames;
  for (int i = 0; i < o.samples; ++i) {
    const bool behind = rng.uniform() < o.out_of_view_share;
    const double d = rng.uniform(o.min_distance_m, o.max_distance_m);
    const double bearing = rng.uniform(-0.6, 0.6) + (behind ? M_PI : 0.0);
    s.ball.spot = Eigen::Vector2d(d * std::cos(bearing), d * std::sin(bearing));
    // Head toward the ball (or straight ahead when it is behind), offset by up to 0.7 of
    // half the field of view each way.
    const double pan = (behind ? 0.0 : bearing) + rng.uniform(-0.35, 0.35) * hfov;
    const double tilt =
        std::atan2(camera_height - s.ball.radius_m, d) + rng.uniform(-0.35, 0.35) * vfov;
    EpisodeOptions options;
    options.policy = std::make_shared<ProbePolicy>(pan, tilt, o.head_sweep_radps);
    const int settle_ticks = static_cast<int>(std::ceil(0.5 * s.camera.rate_hz));
    int tick = 0;
    options.on_frame = [&](const FrameInfo& f) {
      if (tick++ < settle_ticks) return;
      vision::CameraModel cam;
      cam.intrinsics = f.intrinsics;
      cam.parent_from_camera = f.world_from_camera;
      ProbeFrame pf;
      const Eigen::Vector3d& ball = f.ball_position;
      pf.ball_distance_m = ball.head<2>().norm();
      const auto px = cam.project(ball);
      const double r_px =
          px ? cam.intrinsics.fx * s.ball.radius_m / (f.world_from_camera.inverse() * ball).z()
             : 0.0;
      pf.ball_in_view = inside(px, cam.intrinsics, r_px);
      pf.ball_out_of_view = !px || !inside(px, cam.intrinsics, -r_px);
      const vision::Percepts& p = f.vision->percepts;
      pf.ball_seen = p.ball.status == vision::SeenStatus::seen;
      if (pf.ball_seen) pf.ball_error_m = (p.ball.position_m - ball.head<2>()).norm();
      if (s.keeper.script != KeeperScript::none) {
        pf.keeper_in_view = inside(cam.project(f.keeper_position), cam.intrinsics, 2.0);
        pf.keeper_seen = p.keeper.status == vision::SeenStatus::seen;
      }
      for (int side : {1, -1}) {
        const Eigen::Vector2d post = post_axis_xy(s.field, s.goal, side);
        if (inside(cam.project(Eigen::Vector3d(post.x(), post.y(), 0.0)), cam.intrinsics, 2.0))
          ++pf.posts_in_view;
      }
      const auto seen = [](vision::SeenStatus st) { return st == vision::SeenStatus::seen; };
      pf.posts_seen = seen(p.goal.left_post) + seen(p.goal.right_post) + seen(p.goal.unknown_post);
      frames.push_back(pf);
    };
    options.max_ticks = settle_ticks + o.frames_per_sample;
    Episode episode(model, mix64(o.seed + static_cast<std::uint64_t>(i)), &context, options);
    while (!episode.done()) episode.step();
  }
  return frames;
}

}  // namespace spotkick::sim
