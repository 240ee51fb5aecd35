// Measures what a scenario's camera and vision perceive: many short episodes with the kicker
// standing at the centre spot, the ball placed at a seeded distance and bearing, the head
// aimed near it (seeded offsets put the ball all over the image, some samples put it out of
// view), each frame's percepts compared with the ground truth. The kicker is driven by the
// probe's own policy (a measurement harness may aim at the truth; a behaviour never does).
// What docs/perception.md tabulates (bench/perception_table.cpp) and tests assert.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/episode/episode.hpp"

namespace spotkick::sim {

struct ProbeOptions {
  int samples = 100;          ///< ball placements
  int frames_per_sample = 4;  ///< frames measured per placement (after the head settled)
  double min_distance_m = 0.4;
  double max_distance_m = 5.2;
  double out_of_view_share = 0.15;  ///< placements behind the robot (false-ball frames)
  double head_sweep_radps = 0.0;    ///< > 0: the head pans back and forth at this rate (blur)
  std::uint64_t seed = 1;
};

/// One measured frame; distances on the ground from the robot's origin, m.
struct ProbeFrame {
  double ball_distance_m = 0.0;
  bool ball_in_view = false;      ///< wholly inside the image (centre one image radius in)
  bool ball_out_of_view = false;  ///< wholly outside it (or behind the camera)
  bool ball_seen = false;
  double ball_error_m = 0.0;                         ///< |seen - true| when seen
  bool keeper_in_view = false, keeper_seen = false;  ///< foot point inside the image
  int posts_in_view = 0, posts_seen = 0;             ///< post feet inside the image
};

/// Runs the probe on MODEL (its scenario's camera, light and colours) on CONTEXT.
std::vector<ProbeFrame> probe_perception(const EpisodeModel& model, const ProbeOptions& options,
                                         EglContext& context);

}  // namespace spotkick::sim
