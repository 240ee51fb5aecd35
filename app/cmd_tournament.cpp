// `spotkick tournament`, its hidden worker, and `spotkick standings` (sim/match/tournament.hpp).
#include <iostream>

#include "app/cli_values.hpp"
#include "app/commands.hpp"
#include "common/error.hpp"
#include "sim/batch/batch.hpp"
#include "sim/batch/result_files.hpp"
#include "sim/episode/asset_dir.hpp"
#include "sim/match/tournament.hpp"

namespace spotkick::app {

namespace {

std::string venue_of(const TournamentArgs& args) {
  return args.scenario.empty() ? sim::asset_dir() + "/scenarios/default.yaml" : args.scenario;
}

sim::TournamentOptions options_of(const TournamentArgs& args) {
  sim::TournamentOptions opt;
  opt.team_files = args.teams;
  opt.venue_file = venue_of(args);
  opt.overrides.camera_model = args.camera;
  opt.matches = args.matches;
  opt.jobs = args.jobs;
  opt.seed = args.seed;
  opt.out_dir = args.out_dir;
  return opt;
}

void print_standings(const sim::Standings& s, bool json) {
  if (json)
    std::cout << sim::standings_to_json(s).dump() << std::endl;
  else
    std::cout << sim::standings_to_table(s);
}

}  // namespace

int cmd_tournament(const TournamentArgs& args) {
  sim::TournamentOptions opt = options_of(args);
  // Worker processes, not threads: llvmpipe serialises the threads' rasterisation.
  opt.worker_command = {"/proc/self/exe",          "tournament-worker", "--seed",
                        std::to_string(args.seed), "--scenario",        opt.venue_file};
  if (!args.camera.empty())
    opt.worker_command.insert(opt.worker_command.end(), {"--camera", args.camera});
  opt.worker_command.push_back("--");
  opt.worker_command.insert(opt.worker_command.end(), args.teams.begin(), args.teams.end());
  std::tie(opt.shard_index, opt.shard_count) =
      args.shard.empty() ? sim::shard_from_environment(args.shards) : parse_shard(args.shard);
  const sim::TournamentReport r = sim::run_tournament(opt);
  std::cerr << "tournament: played " << r.played << " matches (" << r.trials << " trials), skipped "
            << r.skipped << " already in " << opt.out_dir << "/matches.jsonl";
  if (opt.shard_count > 1)
    std::cerr << " (shard " << opt.shard_index << "/" << opt.shard_count << ")";
  std::cerr << "\n";
  print_standings(r.standings, args.json);
  return r.errors > 0 ? 1 : 0;
}

int cmd_tournament_worker(const TournamentArgs& args) {
  return sim::serve_tournament_worker(options_of(args), args.worker_id);
}

int cmd_standings(const StandingsArgs& args) {
  std::uint64_t seed = 0;
  const std::vector<sim::MatchOutcome> matches = sim::read_matches(args.files, seed);
  const sim::Standings s = sim::compute_standings(matches, seed);
  if (!args.out_dir.empty()) {
    sim::make_output_dir(args.out_dir);
    sim::write_standings(s, args.out_dir,
                         "spotkick tournament: " + std::to_string(s.matches) + " matches");
  }
  print_standings(s, args.json);
  return 0;
}

}  // namespace spotkick::app
