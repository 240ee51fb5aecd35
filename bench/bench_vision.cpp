// Vision core timings, one thread, with their baselines in the same run:
//   exact   = ColorTable::classify_image + seed_fill (the paper's path, bit-exact),
//   cube    = seed_fill_fast: ColorCube straight into run-length rows (Pipeline::process),
//   opencv  = cvtColor BGR->HSV + inRange per class + connectedComponentsWithStats per class,
//   memcpy  = copying the frame (memory bandwidth floor),
//   cube build = compiling the 16 MiB ColorCube (once per Pipeline).
// Frames: tests/vision/testdata/uniform_d1.0_b0_{640,320}.png (rendered by `spotkick
// render`, 5 classes of assets/colors/default.yaml).
#include <benchmark/benchmark.h>

#include <cstring>
#include <iostream>
#include <map>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/support/source_paths.hpp"
#include "vision/color_cube.hpp"
#include "vision/color_table.hpp"
#include "vision/seed_fill.hpp"

namespace {

using namespace spotkick::vision;

// The rendered frame of WIDTH (640 or 320) as loaded (BGR) and as the pipeline gets it (RGB).
struct Frame {
  cv::Mat bgr, rgb;
};
const Frame& frame(int width) {
  static std::map<int, Frame> frames;
  Frame& f = frames[width];
  if (f.bgr.empty()) {
    const std::string path = std::string(SPOTKICK_SOURCE_DIR) +
                             "/tests/vision/testdata/uniform_d1.0_b0_" + std::to_string(width) +
                             ".png";
    f.bgr = cv::imread(path, cv::IMREAD_COLOR);
    if (f.bgr.empty()) {
      std::cerr << "bench_vision: cannot read " << path << "\n";
      std::exit(2);
    }
    cv::cvtColor(f.bgr, f.rgb, cv::COLOR_BGR2RGB);
  }
  return f;
}

const ColorSpec& spec() {
  static const ColorSpec s =
      load_color_spec(std::string(SPOTKICK_SOURCE_DIR) + "/assets/colors/default.yaml");
  return s;
}

const ColorCube& cube() {
  static const ColorCube c{ColorTable(spec())};  // built once, outside the timing
  return c;
}

void BM_Exact(benchmark::State& state) {
  const cv::Mat& rgb = frame(static_cast<int>(state.range(0))).rgb;
  const ColorTable table(spec());
  cv::Mat masks;
  for (auto _ : state) {
    table.classify_image(rgb, masks);
    std::vector<Region> regions = seed_fill(masks, spec());
    benchmark::DoNotOptimize(regions.data());
  }
}

void BM_Cube(benchmark::State& state) {
  const cv::Mat& rgb = frame(static_cast<int>(state.range(0))).rgb;
  const ColorCube& c = cube();
  for (auto _ : state) {
    std::vector<Region> regions = seed_fill_fast(rgb, c, spec());
    benchmark::DoNotOptimize(regions.data());
  }
}

void BM_CubeBuild(benchmark::State& state) {
  const ColorTable table(spec());
  for (auto _ : state) {
    const ColorCube c(table);
    benchmark::DoNotOptimize(c.palette_size());
  }
}

void BM_OpenCv(benchmark::State& state) {
  cv::setNumThreads(1);
  const cv::Mat& bgr = frame(static_cast<int>(state.range(0))).bgr;
  // HSV boxes (OpenCV hue 0..180, value = max channel) like the colour file's loose boxes.
  const cv::Scalar lo[5] = {{3, 130, 15}, {22, 120, 15}, {107, 120, 12}, {50, 130, 12}, {0, 0, 90}};
  const cv::Scalar hi[5] = {
      {21, 255, 255}, {38, 255, 255}, {127, 255, 255}, {73, 255, 255}, {180, 16, 255}};
  cv::Mat hsv, bin, labels, stats, centroids;
  for (auto _ : state) {
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    int n = 0;
    for (int c = 0; c < 5; ++c) {
      cv::inRange(hsv, lo[c], hi[c], bin);
      n += cv::connectedComponentsWithStats(bin, labels, stats, centroids, 8, CV_32S);
    }
    benchmark::DoNotOptimize(n);
  }
}

void BM_Memcpy(benchmark::State& state) {
  const cv::Mat& rgb = frame(static_cast<int>(state.range(0))).rgb;
  cv::Mat copy(rgb.size(), rgb.type());
  const size_t bytes = rgb.total() * rgb.elemSize();
  for (auto _ : state) {
    std::memcpy(copy.data, rgb.data, bytes);
    benchmark::ClobberMemory();
  }
}

BENCHMARK(BM_Exact)->Arg(640)->Arg(320)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(
    benchmark::kMicrosecond);
BENCHMARK(BM_Cube)->Arg(640)->Arg(320)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(
    benchmark::kMicrosecond);
BENCHMARK(BM_OpenCv)->Arg(640)->Arg(320)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(
    benchmark::kMicrosecond);
BENCHMARK(BM_Memcpy)->Arg(640)->Arg(320)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(
    benchmark::kMicrosecond);
BENCHMARK(BM_CubeBuild)->Repetitions(3)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);

// Console output plus the medians, so main can print the ratios.
class MedianReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> median_us;
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs)
      if (r.aggregate_name == "median")
        median_us[r.run_name.function_name + "/" + r.run_name.args] = r.GetAdjustedRealTime();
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
                << exact / cv << ", cube/opencv " << cube / cv << ", exact/memcpy " << exact / mem
                << ", cube/memcpy " << cube / mem << "; targets at 640: cube/opencv"
                << " <= 0.0667, cube/memcpy <= 12, exact/opencv <= 0.333\n";
  }
  return 0;
}
