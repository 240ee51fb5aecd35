#include "sim/episode/result_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <limits>

namespace spotkick::sim {
namespace {

// The bits of a double: "equal" below means the same number, not merely close.
std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// A result with every field set to a value that is not the default, and doubles that have
// no short decimal form.
EpisodeResult full_result() {
  EpisodeResult r;
  r.scenario = "keeper_sway";
  r.seed = std::numeric_limits<std::uint64_t>::max();  // beyond int64 and a double's 53 bits
  r.outcome = Outcome::save;
  r.sim_time_s = 0.1 + 0.2;
  r.shot.time_to_shot_s = 1.0 / 3.0;
  r.shot.shot_speed_mps = std::sqrt(2.0);
  r.shot.crossing = Eigen::Vector2d(-0.123456789012345678, 5e-324);  // a denormal
  r.shot.keeper_at_shot = Eigen::Vector2d(4.5, -M_PI / 10);
  r.shot.keeper_touched = true;
  r.ball_end = Eigen::Vector3d(4.71, -1e-300, 0.07000000000000001);
  r.trace_len = 1234;
  r.final_state = "q4/watch";
  r.robot_profile = "kidsize";
  r.aim = Eigen::Vector2d(-0.61, 0.07);
  r.kick_direction_error_deg = -1.0 / 7.0;
  r.falls = 2;
  r.warnings = 1;
  r.shot.touches = 3;
  r.shot.keeper_penalty = true;
  r.keeper.policy = "agent";
  r.keeper.reaction_s = 0.1 + 1.0 / 30.0;
  r.keeper.dived = true;
  r.keeper.dive_side = "left";
  r.error = "ignored unless the outcome is error";
  return r;
}

TEST(ResultJson, KeysComeInTheDocumentedOrderWithTheirValues) {
  const EpisodeResult r = full_result();
  const nlohmann::ordered_json j = result_to_json(r);
  // docs/design.md, episodes.jsonl (run --json: no index, error only for errors).
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  const std::vector<std::string> want = {"scenario",
                                         "seed",
                                         "outcome",
                                         "sim_time_s",
                                         "time_to_shot_s",
                                         "crossing",
                                         "shot_speed_mps",
                                         "trace_len",
                                         "keeper_at_shot",
                                         "keeper_touched",
                                         "touches",
                                         "keeper_penalty",
                                         "ball_end",
                                         "final_state",
                                         "profile",
                                         "aim",
                                         "kick_direction_error_deg",
                                         "falls",
                                         "warnings",
                                         "keeper"};
  EXPECT_EQ(keys, want);
  EXPECT_EQ(j["touches"], 3);
  EXPECT_EQ(j["keeper_penalty"], true);
  EXPECT_EQ(j["scenario"], "keeper_sway");
  EXPECT_EQ(j["seed"].get<std::uint64_t>(), r.seed);
  EXPECT_EQ(j["outcome"], "save");
  EXPECT_EQ(j["sim_time_s"].get<double>(), r.sim_time_s);
  EXPECT_EQ(j["time_to_shot_s"].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(j["crossing"],
            nlohmann::ordered_json::array({r.shot.crossing->x(), r.shot.crossing->y()}));
  EXPECT_EQ(j["shot_speed_mps"].get<double>(), std::sqrt(2.0));
  EXPECT_EQ(j["trace_len"], 1234);
  EXPECT_EQ(j["keeper_at_shot"], nlohmann::ordered_json::array({4.5, -M_PI / 10}));
  EXPECT_EQ(j["keeper_touched"], true);
  EXPECT_EQ(j["ball_end"], nlohmann::ordered_json::array({4.71, -1e-300, 0.07000000000000001}));
  EXPECT_EQ(j["final_state"], "q4/watch");
  EXPECT_EQ(j["profile"], "kidsize");
  EXPECT_EQ(j["aim"], nlohmann::ordered_json::array({-0.61, 0.07}));
  EXPECT_EQ(j["kick_direction_error_deg"].get<double>(), -1.0 / 7.0);
  EXPECT_EQ(j["falls"], 2);
  EXPECT_EQ(j["warnings"], 1);
  EXPECT_EQ(j["keeper"].dump(), nlohmann::ordered_json({{"policy", "agent"},
                                                        {"reaction_s", 0.1 + 1.0 / 30.0},
                                                        {"dived", true},
                                                        {"dive_side", "left"}})
                                    .dump());
}

// A keeper that never moved or never dived says so with null, not a made-up zero.
TEST(ResultJson, AKeeperThatNeverMovedHasNullReactionAndDiveSide) {
  EpisodeResult r = full_result();
  r.keeper.reaction_s.reset();
  r.keeper.dived = false;
  const nlohmann::ordered_json j = result_to_json(r);
  EXPECT_TRUE(j["keeper"]["reaction_s"].is_null());
  EXPECT_EQ(j["keeper"]["dived"], false);
  EXPECT_TRUE(j["keeper"]["dive_side"].is_null());
}

// Without a kick there is no aim and no direction error: null, not a made-up zero.
TEST(ResultJson, NoKickMeansNullAimAndDirectionError) {
  EpisodeResult r = full_result();
  r.aim.reset();
  r.kick_direction_error_deg.reset();
  const nlohmann::ordered_json j = result_to_json(r);
  EXPECT_TRUE(j["aim"].is_null());
  EXPECT_TRUE(j["kick_direction_error_deg"].is_null());
}

TEST(ResultJson, NumbersSurviveTextExactlyToTheBit) {
  const EpisodeResult r = full_result();
  const nlohmann::json back = nlohmann::json::parse(result_to_json(r).dump());
  EXPECT_EQ(back["seed"].get<std::uint64_t>(), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(bits(back["sim_time_s"].get<double>()), bits(0.1 + 0.2));  // not 0.3
  EXPECT_EQ(bits(back["time_to_shot_s"].get<double>()), bits(1.0 / 3.0));
  EXPECT_EQ(bits(back["shot_speed_mps"].get<double>()), bits(std::sqrt(2.0)));
  EXPECT_EQ(bits(back["crossing"][0].get<double>()), bits(r.shot.crossing->x()));
  EXPECT_EQ(bits(back["crossing"][1].get<double>()), bits(5e-324));
  EXPECT_EQ(bits(back["keeper_at_shot"][1].get<double>()), bits(-M_PI / 10));
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(bits(back["ball_end"][i].get<double>()), bits(r.ball_end[i])) << i;
}

TEST(ResultJson, UnsetOptionalsAreNullAndErrorAppearsOnlyForErrors) {
  EpisodeResult r;  // no shot, no keeper, timeout
  r.error = "not an error outcome";
  nlohmann::ordered_json j = result_to_json(r);
  EXPECT_TRUE(j.at("time_to_shot_s").is_null());
  EXPECT_TRUE(j.at("crossing").is_null());
  EXPECT_TRUE(j.at("keeper_at_shot").is_null());
  EXPECT_FALSE(j.contains("error"));
  EXPECT_EQ(j["shot_speed_mps"], 0.0);
  EXPECT_EQ(j["keeper_touched"], false);
  // Numerical trouble: the ball's end is not finite, so null; the reason is the last key.
  r.outcome = Outcome::error;
  r.ball_end = Eigen::Vector3d(std::nan(""), 0, 0);
  r.error = "ball state is not finite at t = 3.2 s";
  j = result_to_json(r);
  EXPECT_TRUE(j.at("ball_end").is_null());
  ASSERT_TRUE(j.contains("error"));
  EXPECT_EQ(j["error"], "ball state is not finite at t = 3.2 s");
  EXPECT_EQ(j.items().begin().key(), "scenario");
  EXPECT_EQ(std::prev(j.end()).key(), "error");
  EXPECT_EQ(j.dump().find("NaN"), std::string::npos);
}

TEST(ResultJson, OutcomeIsSpelledByToString) {
  for (const Outcome o : {Outcome::goal, Outcome::save, Outcome::miss, Outcome::out,
                          Outcome::timeout, Outcome::error, Outcome::stopped}) {
    EpisodeResult r;
    r.outcome = o;
    const std::string name = result_to_json(r)["outcome"];
    EXPECT_EQ(name, to_string(o));
    EXPECT_EQ(outcome_from_string(name), o) << name;
  }
  EXPECT_EQ(to_string(Outcome::goal), "goal");  // the documented spellings
  EXPECT_EQ(to_string(Outcome::timeout), "timeout");
}

TEST(ResultJson, TraceEntriesCarryTheRequestOfTheirKind) {
  behavior::TraceEntry e;
  e.time_s = 2.0 / 3.0;
  e.state_path = "q2/look_keeper";
  e.letter = "w3";
  e.target = {4.5, -0.475};
  e.head = {0.25, 0.6};
  nlohmann::ordered_json j = trace_to_json(e);
  EXPECT_EQ(j.dump(), R"({"t":0.6666666666666666,"state":"q2/look_keeper","letter":"w3",)"
                      R"("target":[4.5,-0.475],"request":{"kind":"stand"},"head":[0.25,0.6],)"
                      R"("fallen":false})");
  e.fallen = true;
  EXPECT_EQ(trace_to_json(e)["fallen"], true);
  e.motion.kind = robot::MotionRequest::Kind::walk;
  e.motion.walk = {0.2, -0.05, 0.7};
  EXPECT_EQ(trace_to_json(e)["request"].dump(),
            R"({"kind":"walk","vx":0.2,"vy":-0.05,"omega":0.7})");
  e.motion.kind = robot::MotionRequest::Kind::kick;
  e.motion.kick = {robot::Foot::left, 0.6};
  EXPECT_EQ(trace_to_json(e)["request"].dump(), R"({"kind":"kick","foot":"left","strength":0.6})");
  e.motion.kind = robot::MotionRequest::Kind::dive;
  e.motion.dive.side = robot::Foot::right;
  EXPECT_EQ(trace_to_json(e)["request"].dump(), R"({"kind":"dive","side":"right"})");
}

}  // namespace
}  // namespace spotkick::sim
