#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>

#include "app/commands.hpp"
#include "common/error.hpp"
#include "sim/shot_map.hpp"
#include "sim/stats.hpp"

namespace spotkick::app {

namespace {
constexpr double kKidSizeGoalWidthM = 2.6;
constexpr double kKidSizeGoalHeightM = 1.2;
}  // namespace

int cmd_stats(const StatsArgs& args) {
  std::vector<sim::EpisodeRecord> records;
  for (const std::string& path : args.results) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
      throw InputError(path + ": cannot open: " +
                       (errno == ENOENT ? std::string("no such file") : std::strerror(errno)));
    if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not an episodes.jsonl");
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
  sim::check_complete(records, args.allow_gaps);
  const std::vector<sim::ScenarioStats> stats = sim::summarize(records);
  if (args.json) std::cout << sim::stats_to_json(stats).dump() << std::endl;
  else std::cout << sim::stats_to_table(stats);
  if (!args.plot_png.empty())
    // episodes.jsonl does not carry the goal size: draw the KidSize goal (DESIGN.md §8).
    sim::write_shot_map(records, kKidSizeGoalWidthM, kKidSizeGoalHeightM, args.plot_png,
                        "spotkick shot map: " + std::to_string(records.size()) + " episodes");
  if (args.expect_file.empty()) return 0;
  const std::vector<std::string> failures = sim::check_expectations(stats, args.expect_file);
  for (const std::string& f : failures) std::cerr << "stats: FAILED " << f << "\n";
  if (failures.empty()) std::cerr << "stats: all bounds in " << args.expect_file << " hold\n";
  return failures.empty() ? 0 : 1;
}

}  // namespace spotkick::app
