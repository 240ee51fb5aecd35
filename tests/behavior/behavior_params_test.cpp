#include "behavior/behavior_params.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <string>

#include "common/error.hpp"
#include "tests/support/source_paths.hpp"

namespace spotkick::behavior {
namespace {

const std::string kShipped = std::string(SPOTKICK_SOURCE_DIR) + "/assets/behavior/params.yaml";

// Every field of BehaviorParams by its file key ("section.key").
std::map<std::string, std::function<double(const BehaviorParams&)>> fields() {
  return {
      {"symbolizer.lost_frames", [](const BehaviorParams& p) { return p.lost_frames; }},
      {"approach.search_after_frames",
       [](const BehaviorParams& p) { return p.search_after_frames; }},
      {"symbolizer.near_m", [](const BehaviorParams& p) { return p.near_m; }},
      {"symbolizer.near_exit_m", [](const BehaviorParams& p) { return p.near_exit_m; }},
      {"symbolizer.aligned_rad", [](const BehaviorParams& p) { return p.aligned_rad; }},
      {"symbolizer.aligned_offset_m", [](const BehaviorParams& p) { return p.aligned_offset_m; }},
      {"kick.spot_x_m", [](const BehaviorParams& p) { return p.kick_spot_x_m; }},
      {"kick.strength", [](const BehaviorParams& p) { return p.kick_strength; }},
      {"kick.arrive_speed_mps", [](const BehaviorParams& p) { return p.kick_arrive_speed_mps; }},
      {"approach.standoff_m", [](const BehaviorParams& p) { return p.approach_standoff_m; }},
      {"approach.ball_clearance_m", [](const BehaviorParams& p) { return p.ball_clearance_m; }},
      {"timing.look_goal_s", [](const BehaviorParams& p) { return p.look_goal_s; }},
      {"timing.scan_turn_after_s", [](const BehaviorParams& p) { return p.scan_turn_after_s; }},
      {"shot_planner.aim_error_m", [](const BehaviorParams& p) { return p.shot.aim_error_m; }},
      {"shot_planner.contact_sd_deg",
       [](const BehaviorParams& p) { return p.shot.contact_sd_rad * 180.0 / M_PI; }},
      {"shot_planner.kick_speed_mps",
       [](const BehaviorParams& p) { return p.shot.kick_speed_mps; }},
      {"shot_planner.ball_decel_mps2",
       [](const BehaviorParams& p) { return p.shot.ball_decel_mps2; }},
      {"shot_planner.keeper_speed_mps",
       [](const BehaviorParams& p) { return p.shot.keeper_speed_mps; }},
      {"shot_planner.keeper_reaction_s",
       [](const BehaviorParams& p) { return p.shot.keeper_reaction_s; }},
      {"belief.keeper_window_s", [](const BehaviorParams& p) { return p.belief.keeper_window_s; }},
      {"belief.keeper_velocity_window_s",
       [](const BehaviorParams& p) { return p.belief.keeper_velocity_window_s; }},
      {"belief.keeper_lead_s", [](const BehaviorParams& p) { return p.belief.keeper_lead_s; }},
      {"belief.ball_jump_m", [](const BehaviorParams& p) { return p.belief.ball_jump_m; }},
      {"belief.lost_ball_jump_m",
       [](const BehaviorParams& p) { return p.belief.lost_ball_jump_m; }},
      {"belief.post_match_m", [](const BehaviorParams& p) { return p.belief.post_match_m; }},
  };
}

// The shipped file states every threshold, and each equals both the value yaml-cpp reads
// from the file and the built-in default (so code without the file behaves the same).
TEST(BehaviorParams, ShippedFileStatesEveryKeyAndEqualsTheDefaults) {
  const BehaviorParams loaded = load_behavior_params(kShipped);
  const BehaviorParams defaults;
  const YAML::Node raw = YAML::LoadFile(kShipped);
  int keys_in_file = 0;
  for (const auto& section : raw)
    for (const auto& key : section.second) {
      (void)key;
      ++keys_in_file;
    }
  const auto all = fields();
  // The numbers, and one word: the planner's method (default widest_gap, as in the file).
  EXPECT_EQ(keys_in_file, static_cast<int>(all.size()) + 1);
  EXPECT_EQ(raw["shot_planner"]["method"].as<std::string>(), "widest_gap");
  EXPECT_EQ(loaded.shot.method, ShotPlannerParams::Method::widest_gap);
  EXPECT_EQ(defaults.shot.method, ShotPlannerParams::Method::widest_gap);
  for (const auto& [name, get] : all) {
    const size_t dot = name.find('.');
    const YAML::Node v = raw[name.substr(0, dot)][name.substr(dot + 1)];
    ASSERT_TRUE(v.IsDefined()) << name;
    // Degrees in the file are radians inside: equal to a few ulp.
    EXPECT_DOUBLE_EQ(get(loaded), v.as<double>()) << name;
    EXPECT_DOUBLE_EQ(get(defaults), v.as<double>()) << name;
  }
}

// Each key reaches its own field: a file changing one key changes that field alone.
TEST(BehaviorParams, EachKeySetsItsOwnField) {
  const BehaviorParams defaults;
  const auto all = fields();
  for (const auto& [name, get] : all) {
    const size_t dot = name.find('.');
    // 0.9 of the default: inside every range, and near_exit_m stays above near_m.
    const double value = 0.9 * get(defaults);
    std::ostringstream text;
    text.precision(17);
    text << name.substr(0, dot) << ":\n  " << name.substr(dot + 1) << ": " << value << "\n";
    const BehaviorParams p = parse_behavior_params(text.str(), "t.yaml");
    for (const auto& [other, get_other] : all)
      if (other == name)
        EXPECT_DOUBLE_EQ(get_other(p), value) << name;
      else
        EXPECT_EQ(get_other(p), get_other(defaults)) << name << " changed " << other;
  }
}

TEST(BehaviorParams, ThePlannerMethodIsOneOfTwoWords) {
  EXPECT_EQ(
      parse_behavior_params("shot_planner:\n  method: max_probability\n", "t.yaml").shot.method,
      ShotPlannerParams::Method::max_probability);
  try {
    parse_behavior_params("shot_planner:\n  method: best\n", "t.yaml");
    FAIL() << "accepted an unknown method";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("t.yaml:2: key 'shot_planner.method': unknown method 'best'"),
        std::string::npos)
        << e.what();
  }
}

// The kick zone is the robot profile's now: the old keys say where they went.
TEST(BehaviorParams, TheKickZoneKeysPointAtTheProfile) {
  for (const char* key : {"tol_x_m", "tol_y_m", "tol_yaw_rad"}) {
    try {
      parse_behavior_params(std::string("kick:\n  ") + key + ": 0.02\n", "t.yaml");
      FAIL() << key << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("kick_zone.") + key), std::string::npos)
          << e.what();
    }
  }
}

TEST(BehaviorParams, TheFootOffsetIsNotAFileKey) {
  EXPECT_THROW(parse_behavior_params("foot_y_m: 0.05\n", "t.yaml"), InputError);
  EXPECT_THROW(parse_behavior_params("kick:\n  foot_y_m: 0.05\n", "t.yaml"), InputError);
}

}  // namespace
}  // namespace spotkick::behavior
