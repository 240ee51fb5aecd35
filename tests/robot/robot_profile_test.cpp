#include "robot/robot_profile.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include "common/error.hpp"
#include "common/yaml_reader.hpp"
#include "tests/support/source_paths.hpp"

namespace spotkick::robot {
namespace {

const std::string kProfiles = std::string(SPOTKICK_SOURCE_DIR) + "/assets/profiles/";
constexpr double kDeg = M_PI / 180.0;

// Every number of a profile by its file key, in the file's units.
std::map<std::string, std::function<double(const RobotProfile&)>> fields() {
  return {
      {"gait.max_vx_mps", [](const RobotProfile& p) { return p.gait.max_vx_mps; }},
      {"gait.min_vx_mps", [](const RobotProfile& p) { return p.gait.min_vx_mps; }},
      {"gait.max_vy_mps", [](const RobotProfile& p) { return p.gait.max_vy_mps; }},
      {"gait.max_omega_radps", [](const RobotProfile& p) { return p.gait.max_omega_radps; }},
      {"gait.accel_mps2", [](const RobotProfile& p) { return p.gait.accel_mps2; }},
      {"gait.step_period_s", [](const RobotProfile& p) { return p.gait.step_period_s; }},
      {"gait.slip_sigma", [](const RobotProfile& p) { return p.gait.slip_sigma; }},
      {"gait.slip_yaw_sigma_rad", [](const RobotProfile& p) { return p.gait.slip_yaw_sigma_rad; }},
      {"kick.direction_sd_deg",
       [](const RobotProfile& p) { return p.gait.kick_direction_sd_rad / kDeg; }},
      {"kick.speed_rel_sd", [](const RobotProfile& p) { return p.gait.kick_speed_rel_sd; }},
      {"kick_zone.tol_x_m", [](const RobotProfile& p) { return p.kick_zone.tol_x_m; }},
      {"kick_zone.tol_y_m", [](const RobotProfile& p) { return p.kick_zone.tol_y_m; }},
      {"kick_zone.tol_yaw_rad", [](const RobotProfile& p) { return p.kick_zone.tol_yaw_rad; }},
      {"kick_zone.stop_fraction", [](const RobotProfile& p) { return p.kick_zone.stop_fraction; }},
      {"falls.per_step", [](const RobotProfile& p) { return p.gait.fall_per_step; }},
      {"falls.per_step_at_full_speed",
       [](const RobotProfile& p) { return p.gait.fall_per_step_speed; }},
      {"falls.per_step_at_full_turn",
       [](const RobotProfile& p) { return p.gait.fall_per_step_turn; }},
      {"falls.per_kick", [](const RobotProfile& p) { return p.gait.fall_per_kick; }},
      {"falls.lie_s", [](const RobotProfile& p) { return p.gait.fall_lie_s; }},
  };
}

// Each shipped profile states every key, and the loader reads each as yaml-cpp does.
TEST(RobotProfile, ShippedProfilesStateEveryKey) {
  for (const char* name : {"ideal", "kidsize"}) {
    SCOPED_TRACE(name);
    const RobotProfile p = load_robot_profile(kProfiles + name + ".yaml");
    EXPECT_EQ(p.name, name);
    const YAML::Node raw = YAML::LoadFile(kProfiles + name + ".yaml");
    int keys = 0;
    for (const auto& section : raw)
      if (section.second.IsMap()) keys += static_cast<int>(section.second.size());
    EXPECT_EQ(keys, static_cast<int>(fields().size()));
    for (const auto& [key, get] : fields()) {
      const size_t dot = key.find('.');
      const YAML::Node v = raw[key.substr(0, dot)][key.substr(dot + 1)];
      ASSERT_TRUE(v.IsDefined()) << key;
      EXPECT_DOUBLE_EQ(get(p), v.as<double>()) << key;
    }
  }
}

// ideal is the bench's original robot: the built-in defaults, exactly (so a profile-less
// program and the ideal profile play the same episodes, bit for bit).
TEST(RobotProfile, IdealIsTheBuiltInDefaults) {
  const RobotProfile ideal = load_robot_profile(kProfiles + "ideal.yaml");
  const RobotProfile defaults;
  for (const auto& [key, get] : fields()) EXPECT_EQ(get(ideal), get(defaults)) << key;
}

// kidsize carries the public figures it names (assets/profiles/README.md).
TEST(RobotProfile, KidsizeCarriesItsSources) {
  const RobotProfile k = load_robot_profile(kProfiles + "kidsize.yaml");
  EXPECT_NEAR(k.gait.kick_direction_sd_rad, 5.0 * kDeg, 1e-12);  // Rhoban classic kick
  EXPECT_DOUBLE_EQ(k.gait.kick_speed_rel_sd, 0.05);              // distance sd 0.1, d ~ v^2
  EXPECT_DOUBLE_EQ(k.kick_zone.tol_y_m, 0.04);                   // Rhoban zone +-4 cm
  EXPECT_NEAR(k.kick_zone.tol_yaw_rad, 5.0 * kDeg, 1e-4);        // +-5 deg
  EXPECT_DOUBLE_EQ(k.kick_zone.stop_fraction, 1.0);              // kicks inside the zone
}

// Each key reaches its own field and no other.
TEST(RobotProfile, EachKeySetsItsOwnField) {
  const RobotProfile defaults;
  for (const auto& [key, get] : fields()) {
    const size_t dot = key.find('.');
    // Inside every range: 0.9 of the default, or 0.1 where the default is 0.
    const double value = get(defaults) == 0.0 ? 0.1 : 0.9 * get(defaults);
    std::ostringstream text;
    text.precision(17);
    text << key.substr(0, dot) << ":\n  " << key.substr(dot + 1) << ": " << value << "\n";
    const RobotProfile p = parse_robot_profile(text.str(), "p.yaml");
    for (const auto& [other, get_other] : fields())
      if (other == key)
        EXPECT_NEAR(get_other(p), value, 1e-12) << key;
      else
        EXPECT_EQ(get_other(p), get_other(defaults)) << key << " changed " << other;
  }
}

std::string error_of(const std::string& text) {
  try {
    parse_robot_profile(text, "p.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotProfile, BadInputNamesFileLineKeyAndValue) {
  EXPECT_EQ(error_of("kick:\n  direction_sd: 5\n"),
            "p.yaml:2: key 'kick.direction_sd': unknown key");
  EXPECT_EQ(error_of("fall: {}\n"), "p.yaml:1: key 'fall': unknown key");
  EXPECT_EQ(error_of("kick:\n  speed_rel_sd: 0.5\n"),
            "p.yaml:2: key 'kick.speed_rel_sd': value '0.5' outside [0, 0.3]");
  EXPECT_EQ(error_of("kick_zone:\n  stop_fraction: 0\n"),
            "p.yaml:2: key 'kick_zone.stop_fraction': value '0' outside [0.1, 1]");
  EXPECT_EQ(error_of("name: ''\n"),
            "p.yaml:1: key 'name': an empty name (results are keyed by it)");
}

// The scenario's overrides go on top of the file's values, section by section.
TEST(RobotProfile, SectionsReadOverGivenValues) {
  RobotProfile p = load_robot_profile(kProfiles + "kidsize.yaml");
  const YamlDocument doc = YamlDocument::parse("kick: {direction_sd_deg: 10}\n", "s.yaml");
  YamlMap top = doc.root_map();
  read_robot_profile_sections(top, p);
  top.finish();
  EXPECT_NEAR(p.gait.kick_direction_sd_rad, 10.0 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(p.gait.kick_speed_rel_sd, 0.05);  // the file's, untouched
  EXPECT_DOUBLE_EQ(p.kick_zone.tol_y_m, 0.04);
}

}  // namespace
}  // namespace spotkick::robot
