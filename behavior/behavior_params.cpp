#include "behavior/behavior_params.hpp"

#include <cmath>
#include <optional>
#include <sstream>

#include "common/yaml_reader.hpp"

namespace spotkick::behavior {

namespace {

std::string text_of(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void read_symbolizer(YamlMap& m, BehaviorParams& p) {
  p.lost_frames = static_cast<int>(m.get_int("lost_frames", p.lost_frames, 1, 1000));
  p.near_m = m.get_double("near_m", p.near_m, 0.05, 5.0);
  p.near_exit_m = m.get_double("near_exit_m", p.near_exit_m, 0.05, 5.0);
  if (p.near_exit_m < p.near_m)
    m.at("near_exit_m")
        .fail("value '" + text_of(p.near_exit_m) + "' is below near_m (" + text_of(p.near_m) +
              "): it is the hysteresis exit of w3");
  p.aligned_rad = m.get_double("aligned_rad", p.aligned_rad, 0.001, M_PI);
  p.aligned_offset_m = m.get_double("aligned_offset_m", p.aligned_offset_m, 0.001, 1.0);
}

void read_kick(YamlMap& m, BehaviorParams& p) {
  p.kick_spot_x_m = m.get_double("spot_x_m", p.kick_spot_x_m, 0.0, 0.5);
  // The kick zone is the body's (how well it lines up and still hits the ball): it moved to
  // the robot profile.
  for (const char* key : {"tol_x_m", "tol_y_m", "tol_yaw_rad"})
    if (std::optional<YamlValue> v = m.maybe(key))
      v->fail(std::string("moved to the robot profile (assets/profiles/*.yaml): kick_zone.") + key);
  p.kick_strength = m.get_double("strength", p.kick_strength, 0.3, 1.0);
  p.kick_arrive_speed_mps = m.get_double("arrive_speed_mps", p.kick_arrive_speed_mps, 0.0, 20.0);
}

void read_shot_planner(YamlMap& m, ShotPlannerParams& s) {
  if (std::optional<YamlValue> v = m.maybe("method")) {
    const std::string name = v->as_string();
    if (name == "widest_gap") {
      s.method = ShotPlannerParams::Method::widest_gap;
    } else if (name == "max_probability") {
      s.method = ShotPlannerParams::Method::max_probability;
    } else {
      v->fail("unknown method '" + name + "' (widest_gap, max_probability)");
    }
  }
  constexpr double kDeg = M_PI / 180.0;
  s.aim_error_m = m.get_double("aim_error_m", s.aim_error_m, 0.0, 1.0);
  s.contact_sd_rad = m.get_double("contact_sd_deg", s.contact_sd_rad / kDeg, 0.0, 30.0) * kDeg;
  s.kick_speed_mps = m.get_double("kick_speed_mps", s.kick_speed_mps, 0.1, 20.0);
  s.ball_decel_mps2 = m.get_double("ball_decel_mps2", s.ball_decel_mps2, 0.0, 10.0);
  s.keeper_speed_mps = m.get_double("keeper_speed_mps", s.keeper_speed_mps, 0.0, 10.0);
  s.keeper_reaction_s = m.get_double("keeper_reaction_s", s.keeper_reaction_s, 0.0, 10.0);
}

void read_belief(YamlMap& m, BeliefParams& b) {
  b.keeper_window_s = m.get_double("keeper_window_s", b.keeper_window_s, 0.1, 60.0);
  b.keeper_velocity_window_s =
      m.get_double("keeper_velocity_window_s", b.keeper_velocity_window_s, 0.05, 60.0);
  if (b.keeper_velocity_window_s > b.keeper_window_s)
    m.at("keeper_velocity_window_s")
        .fail("value '" + text_of(b.keeper_velocity_window_s) + "' exceeds keeper_window_s (" +
              text_of(b.keeper_window_s) + "): the velocity is fitted to the sightings kept");
  b.keeper_lead_s = m.get_double("keeper_lead_s", b.keeper_lead_s, 0.0, 10.0);
  b.ball_jump_m = m.get_double("ball_jump_m", b.ball_jump_m, 0.01, 10.0);
  b.post_match_m = m.get_double("post_match_m", b.post_match_m, 0.01, 10.0);
  b.lost_ball_jump_m = m.get_double("lost_ball_jump_m", b.lost_ball_jump_m, 0.01, 20.0);
}

BehaviorParams from_document(const YamlDocument& doc) {
  BehaviorParams p;
  YamlMap top = doc.root_map();
  read_section(top, "symbolizer", [&](YamlMap& m) { read_symbolizer(m, p); });
  read_section(top, "kick", [&](YamlMap& m) { read_kick(m, p); });
  read_section(top, "approach", [&](YamlMap& m) {
    p.approach_standoff_m = m.get_double("standoff_m", p.approach_standoff_m, 0.05, 2.0);
    p.ball_clearance_m = m.get_double("ball_clearance_m", p.ball_clearance_m, 0.05, 2.0);
    p.search_after_frames =
        static_cast<int>(m.get_int("search_after_frames", p.search_after_frames, 1, 100000));
  });
  read_section(top, "timing", [&](YamlMap& m) {
    p.look_goal_s = m.get_double("look_goal_s", p.look_goal_s, 0.1, 30.0);
    p.scan_turn_after_s = m.get_double("scan_turn_after_s", p.scan_turn_after_s, 0.1, 60.0);
  });
  read_section(top, "shot_planner", [&](YamlMap& m) { read_shot_planner(m, p.shot); });
  read_section(top, "belief", [&](YamlMap& m) { read_belief(m, p.belief); });
  top.finish();
  return p;
}

}  // namespace

BehaviorParams load_behavior_params(const std::string& path) {
  return from_document(YamlDocument::load(path));
}

BehaviorParams parse_behavior_params(const std::string& text, const std::string& file_name) {
  return from_document(YamlDocument::parse(text, file_name));
}

}  // namespace spotkick::behavior
