// Prints docs/perception.md's tables: what the paper's vision perceives through the ideal
// and the realistic camera under each lighting profile, from sim::probe_perception (ball
// placed at seeded distances and bearings around a standing kicker, head aimed near it).
//   build/release/bench/perception_table [SAMPLES]   (default 150 placements x 4 frames)
// Not a timing benchmark: a measurement, deterministic for a build.
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "sim/batch/perception_probe.hpp"
#include "sim/episode/asset_dir.hpp"

namespace {

using spotkick::sim::ProbeFrame;

struct Condition {
  std::string name;
  std::string yaml;  // scenario sections besides the default keeper
  double sweep_radps = 0.0;
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Cell {
  int in_view = 0, seen = 0;
  std::vector<double> rel_error;
};

std::string pct(int k, int n) {
  if (n == 0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", 100.0 * k / n);
  return buf;
}

std::string pct1(double x) {
  if (std::isnan(x)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", 100.0 * x);
  return buf;
}

// The header of a table with one column per 0.5 m distance bin from 0.5 m.
void print_bin_header(int bins) {
  std::printf("| camera, scene |");
  for (int b = 1; b < bins; ++b) std::printf(" %.1f-%.1f m |", 0.5 * b, 0.5 * (b + 1));
  std::printf("\n|---|");
  for (int b = 1; b < bins; ++b) std::printf("---|");
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const int samples = argc > 1 ? std::atoi(argv[1]) : 150;
  const std::string assets = spotkick::sim::asset_dir();
  const std::vector<Condition> conditions = {
      {"ideal, uniform", "camera: {model: ideal}\n"},
      {"realistic, uniform", ""},
      {"ideal, dim", "camera: {model: ideal}\nlighting: {profile: dim}\ncolors: " + assets +
                         "/colors/ideal_dim.yaml\n"},
      {"realistic, dim", "lighting: {profile: dim}\ncolors: " + assets + "/colors/dim.yaml\n"},
      {"ideal, bright", "camera: {model: ideal}\nlighting: {profile: bright}\n"},
      {"realistic, bright", "lighting: {profile: bright}\n"},
      {"ideal, spot", "camera: {model: ideal}\nlighting: {profile: spot}\n"},
      {"realistic, spot", "lighting: {profile: spot}\n"},
      {"ideal, 3000 K", "camera: {model: ideal}\nlighting: {color_temperature_k: 3000}\n"},
      {"realistic, 3000 K", "lighting: {color_temperature_k: 3000}\n"},
      {"realistic, uniform, head sweeping 2 rad/s", "", 2.0},
      // The light falls to 0.4 over [0.35, 0.95] s; the frames measured (0.5-0.63 s) catch
      // auto exposure behind it (level 0.7 -> 0.4).
      {"realistic, a cloud passing (light to 0.4)",
       "lighting: {cloud: {at_s: 0.35, duration_s: 0.6, depth: 0.6}}\n"},
      {"realistic, uniform, JPEG q80", "camera: {jpeg_quality: 80}\n"},
      // The field look: the realistic camera on the plain world, a rougher turf, white goals.
      {"realistic, uniform, plain look", "scene: {look: plain}\n"},
      {"realistic, uniform, turf grain 0.2 + stripes 0.1",
       "scene: {turf_grain: 0.2, stripe_contrast: 0.1}\n"},
      {"ideal, white goals", "camera: {model: ideal}\nscene: {goals: white}\n"},
      {"realistic, white goals", "scene: {goals: white}\n"},
  };
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("spotkick-perception-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::unique_ptr<spotkick::sim::EglContext> context = spotkick::sim::EglContext::create();
  constexpr int kBins = 10;  // 0.5 m bins from 0 to 5 m
  std::vector<std::vector<Cell>> cells(conditions.size(), std::vector<Cell>(kBins));
  struct Summary {
    int in4 = 0, seen4 = 0, out = 0, false_ball = 0, keeper_in = 0, keeper_seen = 0, posts_in = 0,
        posts_seen = 0;
    std::vector<double> err4;
  };
  std::vector<Summary> summary(conditions.size());
  for (size_t c = 0; c < conditions.size(); ++c) {
    const std::filesystem::path file = dir / ("probe" + std::to_string(c) + ".yaml");
    std::ofstream(file) << "name: probe\nkeeper: {script: static}\n" << conditions[c].yaml;
    const spotkick::sim::EpisodeModel model = spotkick::sim::EpisodeModel::load(file.string());
    spotkick::sim::ProbeOptions options;
    options.samples = samples;
    options.head_sweep_radps = conditions[c].sweep_radps;
    options.seed = 2026;
    for (const ProbeFrame& f : spotkick::sim::probe_perception(model, options, *context)) {
      Summary& s = summary[c];
      if (f.ball_out_of_view) {
        ++s.out;
        s.false_ball += f.ball_seen;
      }
      s.keeper_in += f.keeper_in_view;
      s.keeper_seen += f.keeper_in_view && f.keeper_seen;
      s.posts_in += f.posts_in_view;
      s.posts_seen += std::min(f.posts_seen, f.posts_in_view);
      if (!f.ball_in_view) continue;
      const int bin = std::min(kBins - 1, static_cast<int>(f.ball_distance_m / 0.5));
      Cell& cell = cells[c][static_cast<size_t>(bin)];
      ++cell.in_view;
      cell.seen += f.ball_seen;
      if (f.ball_seen) cell.rel_error.push_back(f.ball_error_m / f.ball_distance_m);
      if (f.ball_distance_m <= 4.0) {
        ++s.in4;
        s.seen4 += f.ball_seen;
        if (f.ball_seen) s.err4.push_back(f.ball_error_m / f.ball_distance_m);
      }
    }
    std::fprintf(stderr, "%s done\n", conditions[c].name.c_str());
  }
  std::filesystem::remove_all(dir);

  std::printf(
      "Ball detection rate, %% of frames with the ball wholly in view (frames in view):\n\n");
  print_bin_header(kBins);
  for (size_t c = 0; c < conditions.size(); ++c) {
    std::printf("| %s |", conditions[c].name.c_str());
    for (int b = 1; b < kBins; ++b) {
      const Cell& cell = cells[c][static_cast<size_t>(b)];
      std::printf(" %s (%d) |", pct(cell.seen, cell.in_view).c_str(), cell.in_view);
    }
    std::printf("\n");
  }
  std::printf("\nMedian ball position error, %% of distance (frames where it was seen):\n\n");
  print_bin_header(kBins);
  for (size_t c = 0; c < conditions.size(); ++c) {
    std::printf("| %s |", conditions[c].name.c_str());
    for (int b = 1; b < kBins; ++b)
      std::printf(" %s |", pct1(median(cells[c][static_cast<size_t>(b)].rel_error)).c_str());
    std::printf("\n");
  }
  std::printf(
      "\nSummary (ball within 4 m; false balls over frames with the ball wholly out of view):\n\n");
  std::printf(
      "| camera, scene | ball detected <= 4 m | median error <= 4 m | false ball / frame | keeper "
      "detected | posts detected |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (size_t c = 0; c < conditions.size(); ++c) {
    const Summary& s = summary[c];
    std::printf("| %s | %s %% (%d) | %s %% | %s %% (%d) | %s %% (%d) | %s %% (%d) |\n",
                conditions[c].name.c_str(), pct(s.seen4, s.in4).c_str(), s.in4,
                pct1(median(s.err4)).c_str(), pct(s.false_ball, s.out).c_str(), s.out,
                pct(s.keeper_seen, s.keeper_in).c_str(), s.keeper_in,
                pct(s.posts_seen, s.posts_in).c_str(), s.posts_in);
  }
  return 0;
}
