#include "py_convert.hpp"

#include <cmath>
#include <string>

#include "sim/episode/policy_error.hpp"

namespace spotkick::python {

namespace {

bool seen(vision::SeenStatus s) { return s == vision::SeenStatus::seen; }

py::dict point(bool is_seen, const Eigen::Vector2d& p) {
  py::dict d;
  d["seen"] = is_seen;
  d["x_m"] = p.x();
  d["y_m"] = p.y();
  return d;
}

py::tuple tuple_of(const Eigen::Vector2d& v) { return py::make_tuple(v.x(), v.y()); }
py::tuple tuple_of(const Eigen::Vector3d& v) { return py::make_tuple(v.x(), v.y(), v.z()); }

// A finite number from VALUE, or PolicyError naming KEY.
double number(py::handle value, const char* key) {
  if (!py::isinstance<py::float_>(value) && !py::isinstance<py::int_>(value))
    throw sim::PolicyError(std::string("action key '") + key + "': expected a number, got " +
                           std::string(py::str(py::repr(value))));
  const double x = value.cast<double>();
  if (!std::isfinite(x))
    throw sim::PolicyError(std::string("action key '") + key +
                           "': not a finite number: " + std::to_string(x));
  return x;
}

std::string text(py::handle value, const char* key) {
  if (!py::isinstance<py::str>(value))
    throw sim::PolicyError(std::string("action key '") + key + "': expected a string, got " +
                           std::string(py::str(py::repr(value))));
  return value.cast<std::string>();
}

// N finite numbers from a sequence VALUE.
std::vector<double> numbers(py::handle value, size_t n, const char* key) {
  if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value) || py::len(value) != n)
    throw sim::PolicyError(std::string("action key '") + key + "': expected " + std::to_string(n) +
                           " numbers, got " + std::string(py::str(py::repr(value))));
  std::vector<double> out;
  for (py::handle item : py::reinterpret_borrow<py::sequence>(value))
    out.push_back(number(item, key));
  return out;
}

bool truthy(py::handle value) {
  const int t = PyObject_IsTrue(value.ptr());
  if (t < 0) throw py::error_already_set();
  return t == 1;
}

py::dict action_dict(py::handle action, const char* who) {
  if (!py::isinstance<py::dict>(action))
    throw sim::PolicyError(std::string("a ") + who + " action is a dict or None, got " +
                           std::string(py::str(py::repr(action))));
  return py::reinterpret_borrow<py::dict>(action);
}

[[noreturn]] void unknown_key(const std::string& key, const char* allowed) {
  throw sim::PolicyError("unknown action key '" + key + "' (" + allowed + ")");
}

}  // namespace

py::dict percepts_to_dict(const vision::Percepts& p) {
  py::dict d;
  py::dict ball = point(seen(p.ball.status), p.ball.position_m);
  ball["confidence"] = p.ball.confidence;
  d["ball"] = ball;
  d["left_post"] = point(seen(p.goal.left_post), p.goal.left_post_m);
  d["right_post"] = point(seen(p.goal.right_post), p.goal.right_post_m);
  d["unknown_post"] = point(seen(p.goal.unknown_post), p.goal.unknown_post_m);
  py::dict keeper = point(seen(p.keeper.status), p.keeper.position_m);
  keeper["half_width_m"] = p.keeper.half_width_m;
  d["keeper"] = keeper;
  return d;
}

py::dict truth_to_dict(const sim::EpisodeTruth& t) {
  py::dict d;
  d["ball_position_m"] = tuple_of(t.ball_position);
  d["ball_velocity_mps"] = tuple_of(t.ball_velocity);
  d["kicker_xy_m"] = tuple_of(Eigen::Vector2d(t.kicker_root.translation().head<2>()));
  const Eigen::Vector3d forward = t.kicker_root.linear().col(0);
  d["kicker_yaw_rad"] = std::atan2(forward.y(), forward.x());
  d["keeper_xy_m"] =
      t.keeper_present
          ? py::object(tuple_of(Eigen::Vector2d(t.keeper_pose.translation().head<2>())))
          : py::object(py::none());
  return d;
}

py::dict keeper_observation_to_dict(const sim::KeeperObservation& o) {
  py::dict d;
  d["time_s"] = o.time_s;
  d["ball_position_m"] = tuple_of(o.ball_position);
  d["ball_velocity_mps"] = tuple_of(o.ball_velocity);
  d["kicker_xy_m"] = tuple_of(o.kicker_xy);
  d["keeper_y_m"] = o.keeper_y_m;
  d["reach_y_m"] = o.reach_y_m;
  d["goal_line_x_m"] = o.goal_line_x_m;
  d["goal_half_width_m"] = o.goal_half_width_m;
  d["spot_m"] = tuple_of(o.spot);
  d["ball_radius_m"] = o.ball_radius_m;
  d["side_speed_mps"] = o.side_speed_mps;
  d["down"] = o.down;
  d["lying"] = o.lying;
  d["play_decided"] = o.play_decided;
  return d;
}

py::dict kicker_input_to_dict(const behavior::BehaviorInput& in, const std::string& state_path) {
  py::dict d;
  d["time_s"] = in.time_s;
  d["percepts"] = percepts_to_dict(in.percepts);
  d["odometry"] = py::make_tuple(in.odometry.x, in.odometry.y, in.odometry.yaw);
  d["velocity"] = tuple_of(in.velocity);
  d["kicking"] = in.kicking;
  d["kicks_done"] = in.kicks_done;
  d["fallen"] = in.fallen;
  d["signal"] = in.signal == behavior::RefereeSignal::goal      ? "goal"
                : in.signal == behavior::RefereeSignal::no_goal ? "no_goal"
                                                                : "none";
  d["state"] = state_path;
  return d;
}

py::object json_to_python(const nlohmann::ordered_json& j) {
  // json.loads of the same text: exactly what a program reading `run --json` gets.
  // Never destroyed: a static py::object would be released after the interpreter is gone.
  static py::object* loads = new py::object(py::module_::import("json").attr("loads"));
  return (*loads)(j.dump());
}

sim::KeeperCommand keeper_command_from(py::handle action, const sim::KeeperObservation& o) {
  sim::KeeperCommand c;
  c.target_y_m = o.keeper_y_m;  // None or {}: stay
  if (action.is_none()) return c;
  constexpr const char* kAllowed = "target_y, dive, dive_y, max_speed_mps, get_up";
  for (const auto& [k, value] : action_dict(action, "keeper")) {
    const std::string key = py::str(k);
    if (key == "target_y") {
      c.target_y_m = number(value, "target_y");
    } else if (key == "dive") {
      const std::string side = text(value, "dive");
      if (side != "left" && side != "right")
        throw sim::PolicyError("action key 'dive': 'left' or 'right', got '" + side + "'");
      c.dive_to_y_m = side == "left" ? o.reach_y_m : -o.reach_y_m;
    } else if (key == "dive_y") {
      c.dive_to_y_m = number(value, "dive_y");
    } else if (key == "max_speed_mps") {
      c.max_speed_mps = number(value, "max_speed_mps");
      if (c.max_speed_mps < 0.0)
        throw sim::PolicyError("action key 'max_speed_mps': negative: " +
                               std::to_string(c.max_speed_mps));
    } else if (key == "get_up") {
      c.get_up = truthy(value);
    } else {
      unknown_key(key, kAllowed);
    }
  }
  return c;
}

KickerAction kicker_action_from(py::handle action) {
  KickerAction a;
  if (action.is_none()) return a;
  constexpr const char* kAllowed = "aim_y, walk, stand, kick, strength, head";
  const py::dict d = action_dict(action, "kicker");
  for (const auto& [k, value] : d) {
    const std::string key = py::str(k);
    if (key == "aim_y") {
      a.aim_y_m = number(value, "aim_y");
    } else if (key == "walk") {
      const std::vector<double> v = numbers(value, 3, "walk");
      robot::MotionRequest m;
      m.kind = robot::MotionRequest::Kind::walk;
      m.walk = {v[0], v[1], v[2]};
      a.motion = m;
    } else if (key == "stand") {
      if (truthy(value)) a.motion = robot::MotionRequest{};
    } else if (key == "kick") {
      const std::string foot = text(value, "kick");
      if (foot != "left" && foot != "right")
        throw sim::PolicyError("action key 'kick': 'left' or 'right', got '" + foot + "'");
      robot::MotionRequest m;
      m.kind = robot::MotionRequest::Kind::kick;
      m.kick.foot = foot == "left" ? robot::Foot::left : robot::Foot::right;
      a.motion = m;
    } else if (key == "head") {
      const std::vector<double> v = numbers(value, 2, "head");
      a.head = robot::HeadRequest{v[0], v[1]};
    } else if (key != "strength") {
      unknown_key(key, kAllowed);
    }
  }
  if (d.contains("strength")) {
    if (!a.motion || a.motion->kind != robot::MotionRequest::Kind::kick)
      throw sim::PolicyError("action key 'strength': only with 'kick'");
    const double s = number(d["strength"], "strength");
    if (s < 0.3 || s > 1.0)
      throw sim::PolicyError("action key 'strength': outside 0.3..1: " + std::to_string(s));
    a.motion->kick.strength = s;
  }
  return a;
}

}  // namespace spotkick::python
