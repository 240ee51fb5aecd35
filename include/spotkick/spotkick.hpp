// spotkick as a library: one include for a program that loads scenarios, steps episodes and
// plugs in its own kicker and keeper policies and percept sources.
//
//   #include <spotkick/spotkick.hpp>
//   auto model = spotkick::EpisodeModel::load("my_scenario.yaml");
//   spotkick::Episode ep(model, 7);          // creates its renderer when perception needs one
//   while (!ep.done()) ep.step();
//   spotkick::EpisodeResult r = ep.result(); // same as `spotkick run my_scenario.yaml --seed 7
//   --json` std::string o = spotkick::to_string(r.outcome);
//
// Find it with CMake: find_package(spotkick REQUIRED) and link spotkick::spotkick.
#pragma once

#include "sim/analysis/stats.hpp"
#include "sim/batch/batch.hpp"
#include "sim/episode/asset_dir.hpp"
#include "sim/episode/episode.hpp"
#include "sim/episode/keeper_policy.hpp"
#include "sim/episode/kicker_policy.hpp"
#include "sim/episode/percept_source.hpp"
#include "sim/episode/policy_error.hpp"
#include "sim/episode/result_json.hpp"
#include "sim/match/match.hpp"
#include "sim/match/team.hpp"
#include "sim/match/tournament.hpp"

namespace spotkick {

using sim::BatchOptions;
using sim::Episode;
using sim::EpisodeModel;
using sim::EpisodeOptions;
using sim::EpisodeResult;
using sim::find_kicker_policy;
using sim::find_percept_source;
using sim::KeeperCommand;
using sim::KeeperObservation;
using sim::KeeperPolicy;
using sim::KickerPolicy;
using sim::load_team;
using sim::PerceptSource;
using sim::play_match;
using sim::PolicyError;
using sim::register_keeper_policy;
using sim::register_kicker_policy;
using sim::register_percept_source;
using sim::result_to_json;
using sim::run_batch;
using sim::run_tournament;
using sim::Team;
using sim::to_string;
using sim::TournamentOptions;
using sim::TournamentSetup;

}  // namespace spotkick
