#include "sim/episode/result_json.hpp"

namespace spotkick::sim {

nlohmann::ordered_json result_to_json(const EpisodeResult& r) {
  nlohmann::ordered_json j;
  j["scenario"] = r.scenario;
  j["seed"] = r.seed;
  j["outcome"] = to_string(r.outcome);
  j["sim_time_s"] = r.sim_time_s;
  j["time_to_shot_s"] = r.shot.time_to_shot_s ? nlohmann::ordered_json(*r.shot.time_to_shot_s)
                                              : nlohmann::ordered_json(nullptr);
  j["crossing"] = r.shot.crossing
                      ? nlohmann::ordered_json::array({r.shot.crossing->x(), r.shot.crossing->y()})
                      : nlohmann::ordered_json(nullptr);
  j["shot_speed_mps"] = r.shot.shot_speed_mps;
  j["trace_len"] = r.trace_len;
  j["keeper_at_shot"] =
      r.shot.keeper_at_shot
          ? nlohmann::ordered_json::array({r.shot.keeper_at_shot->x(), r.shot.keeper_at_shot->y()})
          : nlohmann::ordered_json(nullptr);
  j["keeper_touched"] = r.shot.keeper_touched;
  j["touches"] = r.shot.touches;
  j["keeper_penalty"] = r.shot.keeper_penalty;
  // Non-finite after numerical trouble: null then (JSON has no NaN).
  j["ball_end"] =
      r.ball_end.allFinite()
          ? nlohmann::ordered_json::array({r.ball_end.x(), r.ball_end.y(), r.ball_end.z()})
          : nlohmann::ordered_json(nullptr);
  j["final_state"] = r.final_state;
  j["profile"] = r.robot_profile;
  j["aim"] = r.aim ? nlohmann::ordered_json::array({r.aim->x(), r.aim->y()})
                   : nlohmann::ordered_json(nullptr);
  j["kick_direction_error_deg"] = r.kick_direction_error_deg
                                      ? nlohmann::ordered_json(*r.kick_direction_error_deg)
                                      : nlohmann::ordered_json(nullptr);
  j["falls"] = r.falls;
  j["warnings"] = r.warnings;
  nlohmann::ordered_json keeper;
  keeper["policy"] = r.keeper.policy;
  keeper["reaction_s"] =
      r.keeper.reaction_s ? nlohmann::ordered_json(*r.keeper.reaction_s) : nlohmann::ordered_json();
  keeper["dived"] = r.keeper.dived;
  keeper["dive_side"] =
      r.keeper.dived ? nlohmann::ordered_json(r.keeper.dive_side) : nlohmann::ordered_json();
  j["keeper"] = keeper;
  if (r.outcome == Outcome::error) j["error"] = r.error;
  return j;
}

nlohmann::ordered_json trace_to_json(const behavior::TraceEntry& e) {
  nlohmann::ordered_json j;
  j["t"] = e.time_s;
  j["state"] = e.state_path;
  j["letter"] = e.letter;
  j["target"] = {e.target.x(), e.target.y()};
  nlohmann::ordered_json req;
  switch (e.motion.kind) {
    case robot::MotionRequest::Kind::stand:
      req["kind"] = "stand";
      break;
    case robot::MotionRequest::Kind::walk:
      req["kind"] = "walk";
      req["vx"] = e.motion.walk.vx_mps;
      req["vy"] = e.motion.walk.vy_mps;
      req["omega"] = e.motion.walk.omega_radps;
      break;
    case robot::MotionRequest::Kind::kick:
      req["kind"] = "kick";
      req["foot"] = e.motion.kick.foot == robot::Foot::left ? "left" : "right";
      req["strength"] = e.motion.kick.strength;
      break;
    case robot::MotionRequest::Kind::dive:
      req["kind"] = "dive";
      req["side"] = e.motion.dive.side == robot::Foot::left ? "left" : "right";
      break;
  }
  j["request"] = req;
  j["head"] = {e.head.pan_rad, e.head.tilt_rad};
  j["fallen"] = e.fallen;
  return j;
}

}  // namespace spotkick::sim
