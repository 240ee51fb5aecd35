#include "sim/analysis/shot_map.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

namespace spotkick::sim {
namespace {

EpisodeRecord rec(const std::string& scenario, long long index, const std::string& outcome,
                  const nlohmann::ordered_json& extra) {
  nlohmann::ordered_json j = {{"scenario", scenario},
                              {"index", index},
                              {"outcome", outcome},
                              {"time_to_shot_s", 9.0},
                              {"shot_speed_mps", 3.0}};
  for (const auto& [k, v] : extra.items()) j[k] = v;
  return parse_record(j.dump(), "r.jsonl", 1);
}

// Pixels of exactly the BGR colour C.
int count_colour(const cv::Mat& img, const cv::Vec3b& c) {
  int n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) n += img.at<cv::Vec3b>(y, x) == c;
  return n;
}

cv::Mat draw(const std::vector<EpisodeRecord>& r) {
  // One file per process: ctest runs each test as its own process, two at a time, and a
  // shared name let one read the other's half-written PNG (libpng: bad adaptive filter).
  const std::string path =
      ::testing::TempDir() + "/shot_map_test_" + std::to_string(::getpid()) + ".png";
  write_shot_map(r, 2.6, 1.2, path, "test");
  return cv::imread(path, cv::IMREAD_COLOR);
}

const cv::Vec3b kSave(200, 90, 20), kKeeper(120, 40, 120);

TEST(ShotMap, BallsThatEndedShortAreDrawnWhereTheyStopped) {
  const EpisodeRecord saved_short = rec("a", 0, "save", {{"ball_end", {4.2, 0.4, 0.07}}});
  const EpisodeRecord no_end = rec("a", 0, "save", nlohmann::ordered_json::object());
  // The legend's dot is there in both; the cross only when the end is known.
  EXPECT_GT(count_colour(draw({saved_short}), kSave), count_colour(draw({no_end}), kSave) + 20);
}

TEST(ShotMap, KeeperTicksAreDrawnAndScenariosGetPanelsOfTheirOwn) {
  const EpisodeRecord goal =
      rec("a", 0, "goal", {{"crossing", {0.3, 0.07}}, {"keeper_at_shot", {4.5, -0.2}}});
  const EpisodeRecord other = rec("b", 0, "goal", {{"crossing", {0.3, 0.07}}});
  const EpisodeRecord no_keeper = rec("a", 0, "goal", {{"crossing", {0.3, 0.07}}});
  EXPECT_GT(count_colour(draw({goal}), kKeeper), count_colour(draw({no_keeper}), kKeeper) + 15);
  const cv::Mat one = draw({goal}), two = draw({goal, other});
  EXPECT_EQ(one.cols, 900);
  EXPECT_EQ(two.cols, 2 * 560);  // two panels side by side
}

}  // namespace
}  // namespace spotkick::sim
