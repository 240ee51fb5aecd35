// The CLI contract (README, The command line): render's ground truth, fsm, and bad input ->
// status 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/integration/cli_runner.hpp"

namespace spotkick::testing {
namespace {

// Writes TEXT to a fresh temp file and returns its path.
std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(CliRender, BallCentroidIsWithin2PxOfItsProjectionThroughTheReportedCamera) {
  const std::string png = ::testing::TempDir() + "/render_" + std::to_string(::getpid()) + ".png";
  const CliResult r =
      run_cli("render " + asset("scenarios/default.yaml") + " --seed 3 --out " + png + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const auto& cam = j["camera"];
  Eigen::Matrix4d m;
  for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = cam["world_from_camera"][i].get<double>();
  const Eigen::Vector4d ball(j["ball"]["position"][0], j["ball"]["position"][1],
                             j["ball"]["position"][2], 1.0);
  const Eigen::Vector4d pc = m.inverse() * ball;  // camera frame, OpenCV axes
  ASSERT_GT(pc.z(), 0.0);
  const double u = cam["fx"].get<double>() * pc.x() / pc.z() + cam["cx"].get<double>();
  const double v = cam["fy"].get<double>() * pc.y() / pc.z() + cam["cy"].get<double>();

  // Independent of the vision code: orange pixels by plain RGB ratios, within 40 px of the
  // projection (the venue has other orange-red things: a cone, red boards, skin).
  const cv::Mat bgr = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_EQ(bgr.cols, cam["width"].get<int>());
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      if (std::hypot(x - u, y - v) > 40.0) continue;
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      const int b = p[0], g = p[1], rr = p[2];
      if (rr > 80 && rr > 1.6 * g && b < 0.4 * rr) {
        sx += x;
        sy += y;
        ++n;
      }
    }
  ASSERT_GT(n, 50);
  EXPECT_LT(std::hypot(sx / n - u, sy / n - v), 2.0)
      << "centroid " << sx / n << "," << sy / n << " projection " << u << "," << v;
  EXPECT_DOUBLE_EQ(j["goal"]["left_post"][1].get<double>(), 1.35);
  EXPECT_DOUBLE_EQ(j["ball"]["radius"].get<double>(), 0.07);
}

TEST(CliFsm, RunsThePapersSentenceAndChecksTables) {
  const CliResult r =
      run_cli("fsm run " + asset("behavior/paper.yaml") + " --word w1,w3,w4,w5,w6 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["path"], nlohmann::json({"q0", "q1", "q2", "q3", "q4", "q5"}));
  EXPECT_EQ(j["final"], true);
  EXPECT_EQ(run_cli("fsm check " + asset("behavior/paper.yaml")).status, 0);
  const std::string bad =
      temp_file("nondet.yaml",
                "states: [{id: a}]\nletters: [{id: x}]\ninitial: a\nfinal: [a]\n"
                "transitions:\n  - [a, x, a]\n  - [a, x, a]\n");
  const CliResult b = run_cli("fsm check " + bad);
  EXPECT_EQ(b.status, 2);
  EXPECT_NE(b.err.find(bad + ":7"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("not deterministic"), std::string::npos) << b.err;
}

TEST(CliBadInput, MissingScenarioFileIsStatus2NamingTheFile) {
  const CliResult r = run_cli("run /nonexistent/scenario.yaml --json");
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(r.signalled);
  EXPECT_NE(r.err.find("/nonexistent/scenario.yaml"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(CliBadInput, YamlSyntaxErrorIsStatus2NamingFileAndLine) {
  const std::string path = temp_file("syntax.yaml", "name: x\nfield: {length_m: 9\n");
  const CliResult r = run_cli("run " + path + " --json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(path + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("YAML syntax error"), std::string::npos) << r.err;
}

TEST(CliBadInput, UnknownKeyIsStatus2NamingFileLineAndKey) {
  const std::string path =
      temp_file("unknown.yaml", "name: x\nball:\n  radius_m: 0.07\n  colour: red\n");
  const CliResult r = run_cli("run " + path + " --json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(path + ":4: key 'ball.colour': unknown key"), std::string::npos) << r.err;
}

TEST(CliBadInput, BadValuesAndBadCommandLinesAreStatus2) {
  const std::string path = temp_file("neg.yaml", "goal: {width_m: -2}\n");
  const CliResult r = run_cli("render " + path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("key 'goal.width_m'"), std::string::npos) << r.err;
  EXPECT_EQ(run_cli("run").status, 2);
  EXPECT_EQ(run_cli("frobnicate").status, 2);
  EXPECT_EQ(run_cli("--help").status, 0);
}

}  // namespace
}  // namespace spotkick::testing
