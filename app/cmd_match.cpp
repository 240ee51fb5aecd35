// `spotkick match TEAM_A TEAM_B`: one penalty shoot-out (sim/match/match.hpp).
#include <sys/stat.h>

#include <cstdio>
#include <iostream>
#include <opencv2/imgproc.hpp>

#include "app/commands.hpp"
#include "app/recorder.hpp"
#include "common/error.hpp"
#include "common/image_io.hpp"
#include "sim/episode/asset_dir.hpp"
#include "sim/episode/result_json.hpp"
#include "sim/match/tournament.hpp"
#include "sim/render/render_egl.hpp"

namespace spotkick::app {

namespace {

// DIR/match.png: one row per team, a disc per trial (green goal, red not, grey error), the
// score and the winner.
void write_match_summary(const sim::MatchState& m, const std::string& path) {
  const int n = static_cast<int>(m.trials().size()), step = 46, left = 170;
  cv::Mat img(190, std::max(520, left + ((n + 1) / 2) * step + 40), CV_8UC3,
              cv::Scalar(255, 255, 255));
  const cv::Scalar black(0, 0, 0);
  const std::optional<int> w = m.rules().winner();
  const std::string title = m.teams()[0] + " " + std::to_string(m.rules().score()[0]) + " - " +
                            std::to_string(m.rules().score()[1]) + " " + m.teams()[1] + ": " +
                            (w ? m.teams()[*w] + " wins" : std::string("draw"));
  cv::putText(img, title, cv::Point(10, 28), cv::FONT_HERSHEY_SIMPLEX, 0.6, black);
  std::array<int, 2> col{0, 0};
  for (int t = 0; t < 2; ++t)
    cv::putText(img, m.teams()[t].substr(0, 16), cv::Point(10, 80 + 60 * t),
                cv::FONT_HERSHEY_SIMPLEX, 0.55, black);
  for (const sim::MatchTrial& trial : m.trials()) {
    const std::string outcome = trial.episode.value("outcome", "error");
    const cv::Scalar colour = outcome == "goal"    ? cv::Scalar(60, 170, 40)
                              : outcome == "error" ? cv::Scalar(150, 150, 150)
                                                   : cv::Scalar(40, 40, 210);
    const cv::Point c(left + col[trial.kicking_team]++ * step, 75 + 60 * trial.kicking_team);
    cv::circle(img, c, 16, colour, cv::FILLED);
    cv::putText(img, std::to_string(trial.index + 1), c + cv::Point(-7, 5),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255));
    cv::putText(img, outcome.substr(0, 4), c + cv::Point(-14, 32), cv::FONT_HERSHEY_SIMPLEX, 0.35,
                black);
  }
  if (m.rules().sudden_death_rounds() > 0)
    cv::putText(img,
                "after " + std::to_string(m.rules().sudden_death_rounds()) +
                    " sudden-death round(s); seed " + std::to_string(m.seed()),
                cv::Point(10, 182), cv::FONT_HERSHEY_SIMPLEX, 0.45, black);
  write_png_file(path, img.cols, img.rows, img.channels(), img.data, img.step, true);
}

}  // namespace

int cmd_match(const MatchArgs& args) {
  if (args.teams.size() != 2) throw InputError("match: give two team files");
  sim::ScenarioOverrides overrides;
  overrides.camera_model = args.camera;
  const std::string venue =
      args.scenario.empty() ? sim::asset_dir() + "/scenarios/default.yaml" : args.scenario;
  const sim::TournamentSetup setup(args.teams, venue, overrides, args.seed);
  std::unique_ptr<sim::EglContext> context = sim::EglContext::create();
  if (!args.record_dir.empty()) ::mkdir(args.record_dir.c_str(), 0755);
  int trial_no = 0;
  const sim::TrialRunner run_trial = [&](int kicking, std::uint64_t seed) {
    const size_t k = static_cast<size_t>(kicking), g = 1 - k;
    ++trial_no;
    if (args.record_dir.empty()) return setup.run_trial(k, g, seed, *context);
    // Recorded like `run --record`, one folder per trial.
    char name[64];
    std::snprintf(name, sizeof name, "/trial_%02d_", trial_no);
    const sim::EpisodeModel& model = setup.model(k, g);
    Recorder recorder(args.record_dir + name + setup.teams()[k].name, model.scenario.camera.rate_hz,
                      model.pipeline.spec());
    sim::EpisodeOptions options;
    options.overview_width = Recorder::kOverviewWidth;
    options.overview_height = Recorder::kOverviewHeight;
    options.on_frame = [&](const sim::FrameInfo& f) { recorder.add(f); };
    return sim::result_to_json(sim::run_episode(model, seed, *context, options));
  };
  const sim::MatchState match =
      sim::play_match({setup.teams()[0].name, setup.teams()[1].name}, args.seed, 0, run_trial);
  if (!args.record_dir.empty()) write_match_summary(match, args.record_dir + "/match.png");
  if (args.json)
    std::cout << sim::match_to_json(match).dump() << std::endl;
  else
    std::cout << sim::match_to_text(match);
  return match.errors() > 0 ? 1 : 0;
}

}  // namespace spotkick::app
