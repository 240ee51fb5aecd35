// The oracle percept provider (B-Human's OracledPerceptsProvider): fills the same percept
// structs as vision::Pipeline from ground truth, for what lies inside the head camera's
// image, with seeded Gaussian position noise proportional to distance and a miss rate.
// Behaviour is tested without rendering this way, and vision is scored against it.
#pragma once

#include <Eigen/Geometry>

#include "common/rng.hpp"
#include "sim/episode/scenario.hpp"
#include "vision/camera_model.hpp"
#include "vision/percepts.hpp"

namespace spotkick::sim {

struct OracleParams {
  double noise_rel = 0.02;  ///< position std-dev as a fraction of the distance
  double miss_rate = 0.0;   ///< probability that a visible object is not reported
};

/// Ground truth needed by the oracle (field frame).
struct OracleTruth {
  Eigen::Vector3d ball = Eigen::Vector3d::Zero();
  Eigen::Vector3d keeper = Eigen::Vector3d::Zero();  ///< foot point
  bool keeper_present = true;
  double keeper_half_width_m = 0.11;  ///< the figure's (KeeperAgent::half_width_m)
  double keeper_height_m = 0.5;
};

/// Percepts in the robot frame. CAMERA_IN_WORLD decides what is visible; WORLD_FROM_ROBOT
/// (the true robot frame) expresses positions in the robot frame.
vision::Percepts oracle_percepts(const Scenario& scenario, const OracleTruth& truth,
                                 const vision::CameraModel& camera_in_world,
                                 const Eigen::Isometry3d& world_from_robot,
                                 const OracleParams& params, Rng& rng, double time_s);

}  // namespace spotkick::sim
