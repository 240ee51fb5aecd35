#include "sim/shot_map.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <map>

#include "common/error.hpp"

namespace spotkick::sim {

namespace {

const std::map<std::string, cv::Scalar> kColour = {  // BGR
    {"goal", {60, 170, 40}}, {"save", {200, 90, 20}}, {"miss", {40, 40, 210}},
    {"out", {120, 120, 120}}, {"timeout", {0, 160, 220}}, {"error", {0, 0, 0}}};

}  // namespace

void write_shot_map(const std::vector<EpisodeRecord>& records, double goal_width_m,
                    double goal_height_m, const std::string& path, const std::string& title) {
  const int w = 900, h = 520, left = 70, right = 20, top = 50, bottom = 80;
  const double y_range = 0.5 * goal_width_m + 0.8, z_max = goal_height_m + 0.4;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  // Seen from the field: +y (the kicker's left) is on the image's left.
  const auto px = [&](double y, double z) {
    const double u = left + (y_range - y) / (2 * y_range) * (w - left - right);
    const double v = top + (z_max - z) / z_max * (h - top - bottom);
    return cv::Point(static_cast<int>(u), static_cast<int>(v));
  };
  const cv::Scalar grey(170, 170, 170), black(0, 0, 0);
  // Axes with ticks every 0.5 m.
  cv::line(img, px(y_range, 0), px(-y_range, 0), black, 1);
  for (double y = -y_range + std::fmod(y_range, 0.5); y <= y_range + 1e-9; y += 0.5) {
    cv::line(img, px(y, 0), px(y, 0) + cv::Point(0, 5), black, 1);
    char label[16];
    std::snprintf(label, sizeof label, "%.1f", y);
    cv::putText(img, label, px(y, 0) + cv::Point(-14, 20), cv::FONT_HERSHEY_SIMPLEX, 0.4, black);
  }
  for (double z = 0; z <= z_max + 1e-9; z += 0.5) {
    cv::line(img, px(y_range, z), px(y_range, z) + cv::Point(-5, 0), black, 1);
    char label[16];
    std::snprintf(label, sizeof label, "%.1f", z);
    cv::putText(img, label, px(y_range, z) + cv::Point(-35, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4, black);
  }
  cv::putText(img, "y (m, field frame; kicker's left is left)", cv::Point(w / 2 - 150, h - 25),
              cv::FONT_HERSHEY_SIMPLEX, 0.45, black);
  cv::putText(img, "z (m)", cv::Point(5, top - 10), cv::FONT_HERSHEY_SIMPLEX, 0.45, black);
  cv::putText(img, title, cv::Point(left, 25), cv::FONT_HERSHEY_SIMPLEX, 0.6, black, 1);
  // Goal frame.
  const double hw = 0.5 * goal_width_m;
  cv::rectangle(img, px(hw, 0), px(-hw, goal_height_m), grey, 3);
  // Keeper positions at the shot, as ticks under the goal line; crossings as dots.
  std::map<std::string, int> counts;
  for (const EpisodeRecord& r : records) {
    ++counts[r.outcome];
    const cv::Scalar c = kColour.count(r.outcome) ? kColour.at(r.outcome) : black;
    if (r.keeper_y) {
      const cv::Point k = px(*r.keeper_y, 0);
      cv::line(img, k + cv::Point(0, 8), k + cv::Point(0, 16), cv::Scalar(200, 90, 20), 1);
    }
    if (r.crossing_y && r.crossing_z)
      cv::circle(img, px(*r.crossing_y, *r.crossing_z), 4, c, cv::FILLED, cv::LINE_AA);
  }
  int lx = left;
  for (const auto& [name, n] : counts) {
    const cv::Scalar c = kColour.count(name) ? kColour.at(name) : black;
    cv::circle(img, cv::Point(lx + 5, h - 8), 4, c, cv::FILLED);
    const std::string label = name + " " + std::to_string(n);
    cv::putText(img, label, cv::Point(lx + 14, h - 4), cv::FONT_HERSHEY_SIMPLEX, 0.45, black);
    lx += 30 + 9 * static_cast<int>(label.size());
  }
  cv::putText(img, "| keeper at shot", cv::Point(w - 160, h - 4), cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(200, 90, 20));
  if (!cv::imwrite(path, img)) throw InputError(path + ": cannot write PNG");
}

}  // namespace spotkick::sim
