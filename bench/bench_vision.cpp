// Vision core timings, one thread, with their baselines in the same run:
//   exact   = ColorTable::classify_image + seed_fill (the paper's path, bit-exact),
//   opencv  = cvtColor RGB->HSV + inRange per class + connectedComponentsWithStats per class,
//   cube    = ColorCube::classify_image + seed_fill (fast path, same output as exact),
//   memcpy  = copying the frame (memory bandwidth floor).
// Frames: tests/vision/testdata/*.png when present, else a synthetic field scene.
#include <benchmark/benchmark.h>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vision/color_cube.hpp"
#include "vision/color_table.hpp"
#include "vision/seed_fill.hpp"

namespace {

using namespace spotkick::vision;

// Lit albedo (renderer formula at full diffuse on the ground) as an RGB scalar.
cv::Scalar lit(double r, double g, double b, double shade = 0.967) {
  return cv::Scalar(255 * r * shade, 255 * g * shade, 255 * b * shade);
}

// A plausible 640x480 head-camera frame: sky, field, lines, ball, goal, keeper.
cv::Mat synthetic_frame() {
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(140, 153, 166));
  cv::rectangle(img, cv::Point(0, 150), cv::Point(639, 479), lit(0.10, 0.55, 0.15), -1);
  cv::line(img, cv::Point(0, 250), cv::Point(639, 235), lit(0.95, 0.95, 0.95), 6);
  cv::line(img, cv::Point(120, 479), cv::Point(260, 250), lit(0.95, 0.95, 0.95), 5);
  cv::circle(img, cv::Point(330, 380), 40, lit(0.95, 0.95, 0.95), 4);
  cv::rectangle(img, cv::Point(150, 60), cv::Point(160, 200), lit(0.95, 0.85, 0.10, 0.6), -1);
  cv::rectangle(img, cv::Point(480, 60), cv::Point(490, 200), lit(0.95, 0.85, 0.10, 0.6), -1);
  cv::rectangle(img, cv::Point(150, 60), cv::Point(490, 70), lit(0.95, 0.85, 0.10), -1);
  cv::rectangle(img, cv::Point(360, 130), cv::Point(400, 205), lit(0.10, 0.25, 0.85, 0.6), -1);
  cv::circle(img, cv::Point(300, 330), 22, lit(1.0, 0.45, 0.05), -1, cv::LINE_AA);
  cv::circle(img, cv::Point(306, 336), 12, lit(1.0, 0.45, 0.05, 0.5), -1, cv::LINE_AA);
  cv::Mat noise(img.size(), CV_8UC3);
  cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(3));
  cv::add(img, noise, img);  // saturating; a little sensor-like texture
  return img;
}

// The frames to time, keyed by width: the first PNG of testdata (RGB) or the synthetic one.
const cv::Mat& frame(int width) {
  static std::map<int, cv::Mat> frames;
  if (frames.empty()) {
    cv::Mat big;
    const std::filesystem::path dir = std::filesystem::path(SPOTKICK_SOURCE_DIR) / "tests/vision/testdata";
    if (std::filesystem::is_directory(dir))
      for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".png" && big.empty()) {
          cv::Mat bgr = cv::imread(e.path().string(), cv::IMREAD_COLOR);
          if (!bgr.empty()) cv::cvtColor(bgr, big, cv::COLOR_BGR2RGB);
        }
    if (big.empty()) big = synthetic_frame();
    cv::resize(big, frames[640], cv::Size(640, 480), 0, 0, cv::INTER_AREA);
    cv::resize(big, frames[320], cv::Size(320, 240), 0, 0, cv::INTER_AREA);
  }
  return frames.at(width);
}

const ColorSpec& spec() {
  static const ColorSpec s =
      load_color_spec(std::string(SPOTKICK_SOURCE_DIR) + "/assets/colors/default.yaml");
  return s;
}

void BM_Exact(benchmark::State& state) {
  const cv::Mat& rgb = frame(static_cast<int>(state.range(0)));
  const ColorTable table(spec());
  cv::Mat masks;
  for (auto _ : state) {
    table.classify_image(rgb, masks);
    std::vector<Region> regions = seed_fill(masks, spec());
    benchmark::DoNotOptimize(regions.data());
  }
}

void BM_Cube(benchmark::State& state) {
  const cv::Mat& rgb = frame(static_cast<int>(state.range(0)));
  static const ColorCube cube{ColorTable(spec())};  // built once, outside the timing
  cv::Mat masks;
  for (auto _ : state) {
    cube.classify_image(rgb, masks);
    std::vector<Region> regions = seed_fill(masks, spec());
    benchmark::DoNotOptimize(regions.data());
  }
}

void BM_OpenCv(benchmark::State& state) {
  cv::setNumThreads(1);
  const cv::Mat& rgb = frame(static_cast<int>(state.range(0)));
  // HSV boxes (OpenCV hue 0..180) roughly like the colour file's five loose boxes.
  const cv::Scalar lo[5] = {{5, 150, 12}, {22, 150, 16}, {105, 120, 12}, {53, 100, 12}, {0, 0, 70}};
  const cv::Scalar hi[5] = {{22, 255, 255}, {38, 255, 255}, {124, 255, 255}, {72, 255, 255}, {180, 60, 255}};
  cv::Mat hsv, bin, labels, stats, centroids;
  for (auto _ : state) {
    cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
    int n = 0;
    for (int c = 0; c < 5; ++c) {
      cv::inRange(hsv, lo[c], hi[c], bin);
      n += cv::connectedComponentsWithStats(bin, labels, stats, centroids, 8, CV_32S);
    }
    benchmark::DoNotOptimize(n);
  }
}

void BM_Memcpy(benchmark::State& state) {
  const cv::Mat& rgb = frame(static_cast<int>(state.range(0)));
  cv::Mat copy(rgb.size(), rgb.type());
  const size_t bytes = rgb.total() * rgb.elemSize();
  for (auto _ : state) {
    std::memcpy(copy.data, rgb.data, bytes);
    benchmark::ClobberMemory();
  }
}

BENCHMARK(BM_Exact)->Arg(640)->Arg(320)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Cube)->Arg(640)->Arg(320)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OpenCv)->Arg(640)->Arg(320)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Memcpy)->Arg(640)->Arg(320)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);

// Console output plus the medians, so main can print the ratios.
class MedianReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> median_us;
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs)
      if (r.aggregate_name == "median") median_us[r.run_name.function_name + "/" + r.run_name.args] = r.GetAdjustedRealTime();
  }
};

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  benchmark::Initialize(&argc, argv);
  MedianReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  for (const char* size : {"640", "320"}) {
    const auto get = [&](const std::string& name) {
      const auto it = reporter.median_us.find(name + "/" + size);
      return it == reporter.median_us.end() ? 0.0 : it->second;
    };
    const double exact = get("BM_Exact"), cube = get("BM_Cube"), cv = get("BM_OpenCv"),
                 mem = get("BM_Memcpy");
    if (exact > 0 && cube > 0 && cv > 0 && mem > 0)
      std::cout << "width " << size << " (medians): exact " << exact << " us, cube " << cube
                << " us, opencv " << cv << " us, memcpy " << mem << " us; exact/opencv "
                << exact / cv << ", cube/opencv " << cube / cv << ", exact/memcpy "
                << exact / mem << ", cube/memcpy " << cube / mem << "\n";
  }
  return 0;
}
