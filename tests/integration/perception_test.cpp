// The realistic camera through the paper's vision, measured against the truth with the
// perception probe (sim/batch/perception_probe.hpp): the lens model's round trip, the
// detection and accuracy docs/perception.md reports, and the fast path's agreement with the
// exact one on these frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <tuple>

#include "sim/batch/perception_probe.hpp"

namespace spotkick::sim {
namespace {

std::string scenario_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : v[v.size() / 2];
}

// Known ground points (the ball's centre) through the distorting lens, the sensor and the
// vision back to the ground: with the image noise and blur off, every ball wholly in view up
// to 4 m is found within 1 % of its distance, although k1 bends the image by up to 14 px.
TEST(Perception, TheLensRoundTripFindsGroundPointsWithinOnePercentUpToFourMetres) {
  const EpisodeModel model = EpisodeModel::load(
      scenario_file("lens_only",
                    "keeper: {script: none}\n"
                    "camera: {subframes: 1, full_well_e: 1.0e7, read_noise_e: 0, drop_rate: 0}\n"));
  ASSERT_LT(model.scenario.camera.distortion.k1, -0.1);
  ProbeOptions o;
  o.samples = 30;
  o.frames_per_sample = 1;
  o.max_distance_m = 4.0;
  o.out_of_view_share = 0.0;
  int in_view = 0;
  for (const ProbeFrame& f : probe_perception(model, o, *EglContext::create())) {
    if (!f.ball_in_view) continue;
    ++in_view;
    ASSERT_TRUE(f.ball_seen) << "at " << f.ball_distance_m << " m";
    EXPECT_LT(f.ball_error_m, 0.01 * f.ball_distance_m) << "at " << f.ball_distance_m << " m";
  }
  EXPECT_GE(in_view, 15);
}

// The bar for the shipped camera: under uniform light at least 95 % of the frames
// with the ball in view within 4 m detect it, with a median error of at most 3 % of the
// distance; and a ball is seen where there is none in at most a quarter of the frames
// without one (the venue's orange cone, when the head faces it: a real false ball).
TEST(Perception, TheRealisticCameraDetectsTheBallWithinFourMetres) {
  const EpisodeModel model =
      EpisodeModel::load(scenario_file("realistic", "keeper: {script: static}\n"));
  ProbeOptions o;
  o.samples = 40;
  o.frames_per_sample = 2;
  o.seed = 7;
  int in_view = 0, seen = 0, out = 0, false_balls = 0;
  std::vector<double> rel;
  for (const ProbeFrame& f : probe_perception(model, o, *EglContext::create())) {
    if (f.ball_out_of_view) ++out, false_balls += f.ball_seen;
    if (!f.ball_in_view || f.ball_distance_m > 4.0) continue;
    ++in_view;
    if (f.ball_seen) ++seen, rel.push_back(f.ball_error_m / f.ball_distance_m);
  }
  ASSERT_GE(in_view, 30);
  EXPECT_GE(seen, 0.95 * in_view) << seen << " of " << in_view;
  EXPECT_LE(median(rel), 0.03);
  EXPECT_GT(out, 5);
  EXPECT_LE(false_balls, 0.25 * out) << false_balls << " of " << out;
}

// The fast path (colour cube, run-length seed fill) gives the exact path's regions and
// percepts on realistic frames too: noise, blur, the lens and exposure change nothing there.
TEST(Perception, FastPathGivesTheExactPathsRegionsOnRealisticFrames) {
  const EpisodeModel model = EpisodeModel::load(
      scenario_file("fast_exact", "keeper: {script: sway}\nlighting: {profile: spot}\n"));
  ASSERT_NE(model.pipeline.cube(), nullptr);
  EpisodeOptions options;
  options.max_ticks = 200;
  int compared = 0, frame = 0;
  long long regions = 0;
  options.on_frame = [&](const FrameInfo& f) {
    if (frame++ % 20 != 0) return;  // every 20th frame
    vision::CameraModel cam;
    cam.intrinsics = f.intrinsics;
    const vision::VisionResult fast = model.pipeline.process(*f.image, cam, f.time_s);
    const vision::VisionResult exact = model.pipeline.process_exact(*f.image, cam, f.time_s);
    ASSERT_EQ(fast.regions.size(), exact.regions.size());
    for (size_t k = 0; k < fast.regions.size(); ++k) {
      const vision::Region &a = fast.regions[k], &b = exact.regions[k];
      EXPECT_EQ(std::tie(a.class_index, a.n_loose, a.n_strict, a.kept, a.x0, a.y0, a.x1, a.y1),
                std::tie(b.class_index, b.n_loose, b.n_strict, b.kept, b.x0, b.y0, b.x1, b.y1));
      EXPECT_EQ(a.cx, b.cx);
      EXPECT_EQ(a.cy, b.cy);
      EXPECT_EQ(a.mu11, b.mu11);
    }
    EXPECT_EQ(fast.percepts.ball.position_m, exact.percepts.ball.position_m);
    EXPECT_EQ(fast.percepts.goal.left_post_m, exact.percepts.goal.left_post_m);
    EXPECT_EQ(fast.percepts.keeper.position_m, exact.percepts.keeper.position_m);
    regions += static_cast<long long>(fast.regions.size());
    ++compared;
  };
  run_episode(model, 3, *EglContext::create(), options);
  EXPECT_GE(compared, 8);
  EXPECT_GT(regions, 8 * 3);  // noisy frames hold many regions, most of them dropped
}

}  // namespace
}  // namespace spotkick::sim
