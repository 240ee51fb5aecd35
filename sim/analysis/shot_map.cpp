#include "sim/analysis/shot_map.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "common/error.hpp"
#include "common/image_io.hpp"

namespace spotkick::sim {

namespace {

const std::map<std::string, cv::Scalar> kColour = {  // BGR
    {"goal", {60, 170, 40}},  {"save", {200, 90, 20}},    {"miss", {40, 40, 210}},
    {"out", {120, 120, 120}}, {"timeout", {0, 160, 220}}, {"error", {0, 0, 0}}};
const cv::Scalar kBlack(0, 0, 0), kGrey(170, 170, 170), kKeeper(120, 40, 120);

cv::Scalar colour_of(const std::string& outcome) {
  return kColour.count(outcome) ? kColour.at(outcome) : kBlack;
}

struct Goal {
  double width_m, height_m;
};

// One panel: the goal mouth seen from the field inside AREA. Crossings are dots; an
// episode whose ball never crossed the line (stopped short, saved and kept out, out of play)
// is a cross on the ground at the lateral position where the ball ended; the keeper's
// position at each shot is a tick in the band under the ground line.
void draw_panel(cv::Mat& img, const cv::Rect& area,
                const std::vector<const EpisodeRecord*>& records, const Goal& goal,
                const std::string& title, double scale) {
  const int left = static_cast<int>(55 * scale), right = 10, top = static_cast<int>(30 * scale),
            bottom = static_cast<int>(50 * scale);
  const double y_range = 0.5 * goal.width_m + 0.8, z_max = goal.height_m + 0.4;
  const double font = 0.4 * scale;
  // Seen from the field: +y (the kicker's left) is on the image's left.
  const auto px = [&](double y, double z) {
    y = std::clamp(y, -y_range, y_range);
    const double u = area.x + left + (y_range - y) / (2 * y_range) * (area.width - left - right);
    const double v = area.y + top + (z_max - z) / z_max * (area.height - top - bottom);
    return cv::Point(static_cast<int>(u), static_cast<int>(v));
  };
  cv::line(img, px(y_range, 0), px(-y_range, 0), kBlack, 1);
  for (double y = -y_range + std::fmod(y_range, 0.5); y <= y_range + 1e-9; y += 0.5) {
    cv::line(img, px(y, 0), px(y, 0) + cv::Point(0, 4), kBlack, 1);
    char label[16];
    std::snprintf(label, sizeof label, "%.1f", y);
    cv::putText(img, label, px(y, 0) + cv::Point(-12, static_cast<int>(34 * scale)),
                cv::FONT_HERSHEY_SIMPLEX, font, kBlack);
  }
  for (double z = 0; z <= z_max + 1e-9; z += 0.5) {
    cv::line(img, px(y_range, z), px(y_range, z) + cv::Point(-4, 0), kBlack, 1);
    char label[16];
    std::snprintf(label, sizeof label, "%.1f", z);
    cv::putText(img, label, px(y_range, z) + cv::Point(-32, 4), cv::FONT_HERSHEY_SIMPLEX, font,
                kBlack);
  }
  cv::putText(img, title, cv::Point(area.x + left, area.y + static_cast<int>(20 * scale)),
              cv::FONT_HERSHEY_SIMPLEX, 0.5 * scale, kBlack, 1, cv::LINE_AA);
  const double hw = 0.5 * goal.width_m;
  cv::rectangle(img, px(hw, 0), px(-hw, goal.height_m), kGrey, 3);
  for (const EpisodeRecord* r : records) {
    const cv::Scalar c = colour_of(r->outcome);
    if (r->keeper_y) {
      const cv::Point k = px(*r->keeper_y, 0);
      cv::line(img, k + cv::Point(0, 6), k + cv::Point(0, 18), kKeeper, 2);
    }
    if (r->crossing_y && r->crossing_z) {
      cv::circle(img, px(*r->crossing_y, *r->crossing_z), 4, c, cv::FILLED, cv::LINE_AA);
    } else if (r->end_y && r->time_to_shot_s) {
      const cv::Point e = px(*r->end_y, 0.08);
      cv::line(img, e + cv::Point(-4, -4), e + cv::Point(4, 4), c, 2, cv::LINE_AA);
      cv::line(img, e + cv::Point(-4, 4), e + cv::Point(4, -4), c, 2, cv::LINE_AA);
    }
  }
}

}  // namespace

void write_shot_map(const std::vector<EpisodeRecord>& records, double goal_width_m,
                    double goal_height_m, const std::string& path, const std::string& title) {
  std::map<std::string, std::vector<const EpisodeRecord*>> by_scenario;
  std::map<std::string, int> counts;
  for (const EpisodeRecord& r : records) {
    by_scenario[r.scenario].push_back(&r);
    ++counts[r.outcome];
  }
  // One panel per scenario (small multiples), two columns when there are several.
  const int n = std::max<int>(1, static_cast<int>(by_scenario.size()));
  const int cols = n == 1 ? 1 : 2, rows = (n + cols - 1) / cols;
  const int panel_w = n == 1 ? 900 : 560, panel_h = n == 1 ? 470 : 300;
  const int header = 40, footer = 30;
  cv::Mat img(header + rows * panel_h + footer, cols * panel_w, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(img, title, cv::Point(15, 27), cv::FONT_HERSHEY_SIMPLEX, 0.65, kBlack, 1,
              cv::LINE_AA);
  const Goal goal{goal_width_m, goal_height_m};
  int i = 0;
  for (const auto& [name, list] : by_scenario) {
    const cv::Rect area((i % cols) * panel_w, header + (i / cols) * panel_h, panel_w, panel_h);
    draw_panel(img, area, list, goal, name + " (" + std::to_string(list.size()) + ")",
               n == 1 ? 1.2 : 1.0);
    ++i;
  }
  // Legend: outcome colours with counts over all panels, the two markers, the keeper tick.
  const int ly = img.rows - 10;
  int lx = 15;
  for (const auto& [name, count] : counts) {
    cv::circle(img, cv::Point(lx + 5, ly - 4), 4, colour_of(name), cv::FILLED);
    const std::string label = name + " " + std::to_string(count);
    cv::putText(img, label, cv::Point(lx + 14, ly), cv::FONT_HERSHEY_SIMPLEX, 0.45, kBlack);
    lx += 30 + 9 * static_cast<int>(label.size());
  }
  cv::putText(img, "dot: crossed the line   x: ended short (where it stopped)",
              cv::Point(lx + 10, ly), cv::FONT_HERSHEY_SIMPLEX, 0.45, kBlack);
  cv::putText(img, "| keeper at shot", cv::Point(img.cols - 150, ly), cv::FONT_HERSHEY_SIMPLEX,
              0.45, kKeeper);
  write_png_file(path, img.cols, img.rows, img.channels(), img.data, img.step, true);
}

}  // namespace spotkick::sim
