// Conversions between spotkick's C++ data and Python objects: percepts, ground truth and the
// keeper's observation as dicts (units in the key names, frames as docs/design.md defines
// them), results as the dicts `run --json` prints, and Python actions as commands.
// Every function here needs the GIL.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include "behavior/behavior_types.hpp"
#include "sim/episode/episode.hpp"
#include "sim/episode/keeper_policy.hpp"
#include "vision/percepts.hpp"

namespace spotkick::python {

namespace py = pybind11;

/// {"ball": {"seen", "x_m", "y_m", "confidence"}, "left_post" / "right_post" /
///  "unknown_post": {"seen", "x_m", "y_m"}, "keeper": {"seen", "x_m", "y_m", "half_width_m"}},
/// robot frame (x forward, y left, on the ground); positions are 0 when not seen.
py::dict percepts_to_dict(const vision::Percepts& p);

/// {"ball_position_m": (x, y, z), "ball_velocity_mps", "kicker_xy_m", "kicker_yaw_rad",
///  "keeper_xy_m" (None without a keeper)}, field frame.
py::dict truth_to_dict(const sim::EpisodeTruth& t);

/// The keeper's observation as a Python keeper sees it (field frame; the true ball, as the
/// scripted references see it).
py::dict keeper_observation_to_dict(const sim::KeeperObservation& o);

/// The kicker's input as a Python kicker sees it: time, percepts, odometry, gait state,
/// referee signal, and STATE_PATH (the automaton's state after the last tick).
py::dict kicker_input_to_dict(const behavior::BehaviorInput& in, const std::string& state_path);

/// A JSON value as the Python object json.loads would give.
py::object json_to_python(const nlohmann::ordered_json& j);

/// A keeper action {"target_y": m} | {"dive": "left"|"right"} | {"dive_y": m}, optional
/// "max_speed_mps" and "get_up" (None: stand where it is). Throws sim::PolicyError naming a
/// bad key or value.
sim::KeeperCommand keeper_command_from(py::handle action, const sim::KeeperObservation& o);

/// What a Python kicker asked for this tick.
struct KickerAction {
  std::optional<double> aim_y_m;               ///< the shipped behaviour's aim (set_aim)
  std::optional<robot::MotionRequest> motion;  ///< replaces the behaviour's motion request
  std::optional<robot::HeadRequest> head;      ///< replaces its head request
};
/// A kicker action: None | {"aim_y": m} | {"walk": (vx, vy, omega)} | {"stand": True} |
/// {"kick": "left"|"right", "strength": 0.3..1}, and optionally {"head": (pan, tilt)}.
/// Throws sim::PolicyError naming a bad key or value.
KickerAction kicker_action_from(py::handle action);

}  // namespace spotkick::python
