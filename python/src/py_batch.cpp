// Batches and statistics from Python: the same run_batch as `spotkick batch` (worker threads,
// so policies registered from Python serve them) and the same summary as `spotkick stats`.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "py_convert.hpp"
#include "sim/analysis/stats.hpp"
#include "sim/batch/batch.hpp"

namespace spotkick::python {

namespace {

py::dict run(const std::vector<std::string>& scenarios, long long episodes, int jobs,
             std::uint64_t seed, const std::string& out_dir, const std::string& behavior,
             const std::string& params, const std::string& profile, const std::string& camera,
             bool progress) {
  sim::BatchOptions opt;
  opt.scenario_files = scenarios;
  opt.episodes = episodes;
  opt.jobs = jobs;
  opt.seed = seed;
  opt.out_dir = out_dir;
  opt.overrides.behavior_table = behavior;
  opt.overrides.params_file = params;
  opt.overrides.robot_profile = profile;
  opt.overrides.camera_model = camera;
  opt.progress_bar = progress;
  sim::BatchReport report;
  {
    py::gil_scoped_release nogil;
    report = sim::run_batch(opt);
  }
  py::dict d;
  d["ran"] = report.ran;
  d["skipped"] = report.skipped;
  d["errors"] = report.errors;
  return d;
}

// LINES: episodes.jsonl lines (JSON text); the summary `spotkick stats --json` prints.
py::object stats(const std::vector<std::string>& lines, const std::string& source) {
  std::vector<sim::EpisodeRecord> records;
  for (size_t i = 0; i < lines.size(); ++i)
    records.push_back(sim::parse_record(lines[i], source, static_cast<int>(i + 1)));
  sim::check_complete(records, /*allow_gaps=*/true);
  return json_to_python(sim::stats_to_json(sim::summarize(records)));
}

}  // namespace

void bind_batch(py::module_& m) {
  m.def("_batch", &run, py::arg("scenarios"), py::arg("episodes"), py::arg("jobs"), py::arg("seed"),
        py::arg("out_dir"), py::arg("behavior") = "", py::arg("params") = "",
        py::arg("profile") = "", py::arg("camera") = "", py::arg("progress") = false);
  m.def("_stats", &stats, py::arg("lines"), py::arg("source") = "records");
  m.def("episode_seed", &sim::episode_seed, py::arg("seed"), py::arg("scenario"), py::arg("index"),
        "The seed of episode INDEX of scenario NAME in a batch seeded SEED.");
}

}  // namespace spotkick::python
