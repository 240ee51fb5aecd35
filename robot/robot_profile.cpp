#include "robot/robot_profile.hpp"

#include <cmath>

#include "common/input_file.hpp"
#include "common/yaml_reader.hpp"

namespace spotkick::robot {

namespace {

constexpr double kDeg = M_PI / 180.0;

void read_gait(YamlMap& m, GaitParams& g) {
  g.max_vx_mps = m.get_double("max_vx_mps", g.max_vx_mps, 0.01, 2.0);
  g.min_vx_mps = m.get_double("min_vx_mps", g.min_vx_mps, -2.0, 0.0);
  g.max_vy_mps = m.get_double("max_vy_mps", g.max_vy_mps, 0.0, 2.0);
  g.max_omega_radps = m.get_double("max_omega_radps", g.max_omega_radps, 0.01, 10.0);
  g.accel_mps2 = m.get_double("accel_mps2", g.accel_mps2, 0.01, 20.0);
  g.step_period_s = m.get_double("step_period_s", g.step_period_s, 0.1, 2.0);
  g.slip_sigma = m.get_double("slip_sigma", g.slip_sigma, 0.0, 0.5);
  g.slip_yaw_sigma_rad = m.get_double("slip_yaw_sigma_rad", g.slip_yaw_sigma_rad, 0.0, 0.5);
}

void read_kick(YamlMap& m, GaitParams& g) {
  g.kick_direction_sd_rad =
      m.get_double("direction_sd_deg", g.kick_direction_sd_rad / kDeg, 0.0, 30.0) * kDeg;
  g.kick_speed_rel_sd = m.get_double("speed_rel_sd", g.kick_speed_rel_sd, 0.0, 0.3);
}

void read_falls(YamlMap& m, GaitParams& g) {
  g.fall_per_step = m.get_double("per_step", g.fall_per_step, 0.0, 1.0);
  g.fall_per_step_speed = m.get_double("per_step_at_full_speed", g.fall_per_step_speed, 0.0, 1.0);
  g.fall_per_step_turn = m.get_double("per_step_at_full_turn", g.fall_per_step_turn, 0.0, 1.0);
  g.fall_per_kick = m.get_double("per_kick", g.fall_per_kick, 0.0, 1.0);
  g.fall_lie_s = m.get_double("lie_s", g.fall_lie_s, 0.0, 60.0);
}

void read_zone(YamlMap& m, KickZone& z) {
  z.tol_x_m = m.get_double("tol_x_m", z.tol_x_m, 0.001, 0.2);
  z.tol_y_m = m.get_double("tol_y_m", z.tol_y_m, 0.001, 0.2);
  z.tol_yaw_rad = m.get_double("tol_yaw_rad", z.tol_yaw_rad, 0.001, 0.5 * M_PI);
  z.stop_fraction = m.get_double("stop_fraction", z.stop_fraction, 0.1, 1.0);
}

RobotProfile from_document(const YamlDocument& doc) {
  YamlMap top = doc.root_map();
  RobotProfile p;
  p.file = doc.file();
  p.name = top.get_string("name", file_stem(doc.file()));
  if (p.name.empty()) top.at("name").fail("an empty name (results are keyed by it)");
  read_robot_profile_sections(top, p);
  top.finish();
  return p;
}

}  // namespace

void read_robot_profile_sections(YamlMap& top, RobotProfile& p) {
  read_section(top, "gait", [&](YamlMap& m) { read_gait(m, p.gait); });
  read_section(top, "kick", [&](YamlMap& m) { read_kick(m, p.gait); });
  read_section(top, "kick_zone", [&](YamlMap& m) { read_zone(m, p.kick_zone); });
  read_section(top, "falls", [&](YamlMap& m) { read_falls(m, p.gait); });
}

RobotProfile load_robot_profile(const std::string& path) {
  return from_document(YamlDocument::load(path));
}

RobotProfile parse_robot_profile(const std::string& text, const std::string& file_name) {
  return from_document(YamlDocument::parse(text, file_name));
}

}  // namespace spotkick::robot
