// End-to-end episodes through the CLI: the run --json contract and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "tests/integration/cli_runner.hpp"

namespace spotkick::testing {
namespace {

// The default scenario (assets/scenarios/default.yaml: keeper swaying 0.5 m over 5 s) with
// seed 1 is deterministic (fixed physics steps, seeded noise, -ffp-contract=off), so its
// result is pinned: a goal, and the values it had when recorded (2026-12-20, llvmpipe). A
// change here means the episode changed; update the numbers only for an intended change.
TEST(Episode, RunJsonHasTheContractKeysAndTheRecordedOutcome) {
  const std::string cmd = "run " + asset("scenarios/default.yaml") + " --seed 1 --json";
  const CliResult r = run_cli(cmd);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"scenario", "seed", "outcome", "sim_time_s", "time_to_shot_s", "crossing",
                          "shot_speed_mps", "trace_len", "keeper_at_shot", "keeper_touched",
                          "final_state", "profile", "aim", "kick_direction_error_deg", "falls"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["scenario"], "default");
  EXPECT_EQ(j["seed"], 1);
  ASSERT_EQ(j["outcome"], "goal") << r.out;
  EXPECT_EQ(j["final_state"], "q5/wait");  // the automaton's final state after a goal
  EXPECT_EQ(j["keeper_touched"], false);
  EXPECT_EQ(j["profile"], "kidsize");  // every shipped scenario's default
  EXPECT_EQ(j["falls"], 0);
  // A goal: the whole ball inside the posts (goal 2.6 m, ball radius 0.07 m) and, for a
  // rolling shot, its centre at the ball's radius above the ground.
  ASSERT_TRUE(j["crossing"].is_array());
  const double y = j["crossing"][0].get<double>(), z = j["crossing"][1].get<double>();
  EXPECT_LE(std::abs(y) + 0.07, 1.3);
  EXPECT_NEAR(z, 0.07, 0.005);
  // Recorded under kidsize, the realistic camera and the realistic look (1.038 under the
  // ideal camera, 0.777 with the ideal robot too): the aim right of the keeper, the kick
  // 3.5 deg back toward it.
  EXPECT_NEAR(y, -0.830, 0.02);
  EXPECT_NEAR(j["time_to_shot_s"].get<double>(), 9.48, 0.1);   // recorded
  EXPECT_NEAR(j["shot_speed_mps"].get<double>(), 3.59, 0.05);  // recorded
  // The aim, the direction error and the crossing agree: from the mark 1.5 m out, a heading
  // off by the error from the aim's lands where the ball crossed (to the kick point's
  // offset from the mark and the roll's curve: 2 cm).
  ASSERT_TRUE(j["aim"].is_array());
  const double aim_y = j["aim"][0].get<double>();
  EXPECT_NEAR(j["aim"][1].get<double>(), 0.07, 1e-12);  // the ball centre's height
  const double err = j["kick_direction_error_deg"].get<double>() * M_PI / 180.0;
  EXPECT_NEAR(1.5 * std::tan(std::atan2(aim_y, 1.5) + err), y, 0.02);
  EXPECT_LT(j["time_to_shot_s"].get<double>(), j["sim_time_s"].get<double>());
  // The keeper stands on its goal line (x = 4.5) within the sway range at the shot.
  ASSERT_TRUE(j["keeper_at_shot"].is_array());
  EXPECT_NEAR(j["keeper_at_shot"][0].get<double>(), 4.5, 0.1);
  EXPECT_LE(std::abs(j["keeper_at_shot"][1].get<double>()), 0.5 + 1e-9);
  // 30 Hz control ticks over the episode.
  EXPECT_NEAR(j["trace_len"].get<double>(), 30.0 * j["sim_time_s"].get<double>(), 2.0);
  // And the same bytes a second time.
  EXPECT_EQ(run_cli(cmd).out, r.out);
}

TEST(Episode, SameScenarioAndSeedGiveByteIdenticalJson) {
  const std::string cmd = "run " + asset("scenarios/default.yaml") + " --seed 7 --json";
  const CliResult a = run_cli(cmd);
  const CliResult b = run_cli(cmd);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  const CliResult c = run_cli("run " + asset("scenarios/default.yaml") + " --seed 8 --json");
  EXPECT_NE(a.out, c.out);  // the seed matters (slip noise differs)
}

TEST(Episode, RecordWritesOneTraceLinePerTick) {
  const std::string dir = ::testing::TempDir() + "/rec_" + std::to_string(::getpid());
  const CliResult r =
      run_cli("run " + asset("scenarios/default.yaml") + " --seed 2 --json --record " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  std::ifstream in(dir + "/trace.jsonl");
  std::string line;
  size_t n = 0;
  std::set<std::string> top_states;
  while (std::getline(in, line)) {
    const nlohmann::json t = nlohmann::json::parse(line);
    top_states.insert(t["state"].get<std::string>().substr(0, 2));
    ++n;
  }
  EXPECT_EQ(n, j["trace_len"].get<size_t>());
  EXPECT_TRUE(top_states.count("q1"));
  EXPECT_TRUE(top_states.count("q4"));
  // Both videos are MP4 files (an 'ftyp' box first), written through the dlopened module,
  // and the stills are PNGs of the camera's and the overview's size.
  for (const char* video : {"/camera.mp4", "/overview.mp4"}) {
    std::ifstream v(dir + video, std::ios::binary);
    char head[8] = {0};
    v.read(head, 8);
    EXPECT_EQ(std::string(head + 4, 4), "ftyp") << video;
  }
  EXPECT_EQ(cv::imread(dir + "/camera_kick.png").size(), cv::Size(320, 240));
  EXPECT_EQ(cv::imread(dir + "/overview_kick.png").size(), cv::Size(640, 360));
}

// Without its video module, --record is a clear error naming the module (exit 2).
TEST(Episode, RecordWithoutTheVideoModuleSaysWhatIsMissing) {
  const std::string dir = ::testing::TempDir() + "/rec_nomod_" + std::to_string(::getpid());
  const CliResult r = run_cli_env("SPOTKICK_VIDEO_MODULE=/nonexistent/libspotkick_video.so",
                                  "run " + asset("scenarios/default.yaml") + " --record " + dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("camera.mp4: cannot write a video: the video module "
                       "libspotkick_video.so was not found (/nonexistent/libspotkick_video.so"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace spotkick::testing
