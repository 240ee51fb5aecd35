#include "sim/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

namespace spotkick::sim {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_scenario(yaml, "s.yaml", ".");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, DefaultsFollowKidSizeLaws) {
  const Scenario s = parse_scenario("name: x\n", "dir/x.yaml", "dir");
  EXPECT_DOUBLE_EQ(s.field.length_m, 9.0);
  EXPECT_DOUBLE_EQ(s.field.width_m, 6.0);
  EXPECT_DOUBLE_EQ(s.goal.width_m, 2.6);
  EXPECT_DOUBLE_EQ(s.goal.height_m, 1.2);
  EXPECT_DOUBLE_EQ(s.goal.depth_m, 0.6);
  EXPECT_DOUBLE_EQ(s.ball.spot.x(), 3.0);  // 1.5 m from the goal line at x = 4.5
  EXPECT_DOUBLE_EQ(s.kicker.start.x, 2.0);
  EXPECT_DOUBLE_EQ(s.time_limit_s, 60.0);
}

TEST(Scenario, ReadsKeysAndConvertsDegrees) {
  const Scenario s = parse_scenario(
      "kicker: {start: [1.0, 0.5, 90]}\nkeeper: {script: sway, amplitude_m: 0.4, phase_deg: 180}\n"
      "camera: {width: 640, height: 480, hfov_deg: 90}\ncolors: c.yaml\n",
      "d/s.yaml", "d");
  EXPECT_NEAR(s.kicker.start.yaw, M_PI / 2, 1e-12);
  EXPECT_NEAR(s.keeper.phase_rad, M_PI, 1e-12);
  EXPECT_EQ(s.keeper.script, KeeperScript::sway);
  EXPECT_NEAR(s.camera.hfov_rad, M_PI / 2, 1e-12);
  EXPECT_EQ(s.colors_file, "d/c.yaml");
  EXPECT_EQ(s.name, "s");
}

TEST(Scenario, BadInputNamesFileLineAndKey) {
  EXPECT_EQ(error_of("field:\n  lenght_m: 9\n"), "s.yaml:2: key 'field.lenght_m': unknown key");
  EXPECT_EQ(error_of("bogus: 1\n"), "s.yaml:1: key 'bogus': unknown key");
  EXPECT_EQ(error_of("ball:\n  radius_m: -0.1\n"),
            "s.yaml:2: key 'ball.radius_m': value '-0.1' outside [0.01, 1]");
  EXPECT_EQ(error_of("keeper: {script: dance}\n"),
            "s.yaml:1: key 'keeper.script': unknown keeper script 'dance' (none, static, sway, random_walk, track_ball, dive)");
  EXPECT_NE(error_of("keeper: {y_m: 2.0}\n").find("keeper would leave the goal"),
            std::string::npos);
  EXPECT_NE(error_of("ball: {spot: [9, 0]}\n").find("ball spot is off the field"),
            std::string::npos);
  EXPECT_NE(error_of("camera: {width: abc}\n").find("expected an integer, got 'abc'"),
            std::string::npos);
  EXPECT_NE(error_of("field: [1, 2\n").find("YAML syntax error"), std::string::npos);
}

TEST(Scenario, ShippedScenariosLoad) {
  for (const char* name : {"default", "no_keeper", "keeper_static_centre", "keeper_static_left",
                           "keeper_sway", "keeper_track", "keeper_dive", "ball_offset",
                           "dim_light", "spot_light"}) {
    const std::string path =
        std::string(SPOTKICK_SOURCE_DIR) + "/assets/scenarios/" + name + ".yaml";
    EXPECT_NO_THROW(load_scenario(path)) << path;
  }
}

}  // namespace
}  // namespace spotkick::sim
