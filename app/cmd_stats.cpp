#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>

#include "app/commands.hpp"
#include "app/image_files.hpp"
#include "common/error.hpp"
#include "sim/analysis/baseline_gate.hpp"
#include "sim/analysis/shot_map.hpp"
#include "sim/analysis/stats.hpp"
#include "sim/batch/provenance.hpp"

namespace spotkick::app {

namespace {
constexpr double kKidSizeGoalWidthM = 2.6;
constexpr double kKidSizeGoalHeightM = 1.2;
}  // namespace

namespace {

// The episodes of every results file; a missing, non-regular or empty file is an error.
std::vector<sim::EpisodeRecord> read_results(const StatsArgs& args) {
  std::vector<sim::EpisodeRecord> records;
  for (const std::string& path : args.results) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
      throw InputError(path + ": cannot open: " +
                       (errno == ENOENT ? std::string("no such file") : std::strerror(errno)));
    if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not an episodes.jsonl");
    if (!S_ISREG(st.st_mode))
      throw InputError(path + ": not a regular file (a device, FIFO or socket)");
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open: " + std::strerror(errno));
    std::string line;
    int n = 0;
    const size_t before = records.size();
    while (std::getline(in, line)) {
      ++n;
      if (!line.empty()) records.push_back(sim::parse_record(line, path, n));
    }
    // An empty file is a lost result (a batch that never ran), not zero episodes; only one
    // shard summarised on its own may hold none (more shards than episodes).
    if (records.size() == before && !args.allow_gaps)
      throw InputError(path + ": no episodes in the file");
  }
  return records;
}

void write_baseline(const std::vector<sim::EpisodeRecord>& records, const std::string& path) {
  sim::Baseline baseline;
  baseline.scenarios = sim::gate_samples(records);
  errno = 0;
  std::ofstream out(path);
  out << sim::baseline_to_json(baseline).dump(2) << "\n";
  out.flush();
  if (!out) throw InputError(path + ": cannot write: " + std::strerror(errno));
  std::cerr << "stats: wrote the baseline " << path << "\n";
}

// 1 when a bound of EXPECT_FILE fails.
int check_expect(const std::vector<sim::ScenarioStats>& stats, const std::string& expect_file) {
  std::vector<std::string> not_checked;
  const std::vector<std::string> failures =
      sim::check_expectations(stats, expect_file, &not_checked);
  if (!not_checked.empty())
    std::cerr << "stats: not checked (no episodes in these results): "
              << sim::join(not_checked, ", ") << "\n";
  for (const std::string& f : failures) std::cerr << "stats: FAILED " << f << "\n";
  if (failures.empty()) std::cerr << "stats: all bounds in " << expect_file << " hold\n";
  return failures.empty() ? 0 : 1;
}

// 1 when a scenario differs significantly from BASELINE_FILE.
int check_baseline(const std::vector<sim::EpisodeRecord>& records,
                   const std::string& baseline_file) {
  const sim::Baseline baseline = sim::load_baseline(baseline_file);
  const sim::GateReport report = sim::compare_with_baseline(sim::gate_samples(records), baseline);
  std::cerr << "stats: against the baseline " << baseline_file << "\n"
            << sim::gate_report_table(report);
  for (const std::string& f : report.failures) std::cerr << "stats: FAILED " << f << "\n";
  if (!report.failures.empty()) return 1;
  std::cerr << "stats: no significant change from the baseline\n";
  return 0;
}

}  // namespace

int cmd_stats(const StatsArgs& args) {
  if (!args.plot_png.empty()) check_png_output("--plot", args.plot_png);
  const std::vector<sim::EpisodeRecord> records = read_results(args);
  sim::check_complete(records, args.allow_gaps);
  if (!args.allow_mixed) sim::check_one_experiment(records);
  const std::vector<sim::ScenarioStats> stats = sim::summarize(records);
  if (args.json)
    std::cout << sim::stats_to_json(stats).dump() << std::endl;
  else
    std::cout << sim::stats_to_table(stats);
  if (!args.plot_png.empty())
    // episodes.jsonl does not carry the goal size: draw the KidSize goal (KidSize laws;
    // docs/design.md, Scenario files).
    sim::write_shot_map(records, kKidSizeGoalWidthM, kKidSizeGoalHeightM, args.plot_png,
                        "spotkick shot map: " + std::to_string(records.size()) + " episodes");
  if (!args.write_baseline_file.empty()) write_baseline(records, args.write_baseline_file);
  int status = 0;
  if (!args.expect_file.empty()) status |= check_expect(stats, args.expect_file);
  if (!args.baseline_file.empty()) status |= check_baseline(records, args.baseline_file);
  return status;
}

}  // namespace spotkick::app
