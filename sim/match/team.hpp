// A team (assets/teams/*.yaml): a name, its kicker (behaviour table, thresholds, robot
// profile, policy, colour file) and its keeper. A team file is a scenario fragment: the
// sections it may hold are read by the scenario reader, with the same keys, checks and
// messages; what belongs to the venue (field, ball, camera, light, ...) is refused there.
//
//   name: paper                      # default: the file's stem
//   behavior: ../behavior/paper.yaml # the kicker's automaton table
//   kicker: {params: ../behavior/params.yaml, profile: kidsize, policy: automaton}
//   profile: {kick: {direction_sd_deg: 6}}   # overrides of the robot profile (optional)
//   colors: ../colors/default.yaml   # the kicker's colour file, or one per camera model
//   keeper: {script: dive, reaction_delay_s: 0.2}   # required: who keeps goal
//
// A trial's scenario is the venue's scenario with the kicking team's kicker and the
// defending team's keeper (trial_scenario).
#pragma once

#include <string>
#include <vector>

#include "sim/episode/scenario.hpp"

namespace spotkick::sim {

struct Team {
  std::string name;
  std::string file;
  /// The file read as a scenario: its kicker, behavior, colors and keeper sections.
  Scenario as_scenario;
};

/// Reads and validates PATH; throws InputError naming file, line and key.
Team load_team(const std::string& path);

/// The scenario of one trial on VENUE: KICKING's kicker (table, thresholds, profile,
/// policy, colour file where it names one) against KEEPING's keeper; everything else is the
/// venue's. Throws InputError (naming the keeping team's file) when that keeper does not fit
/// the venue's goal.
Scenario trial_scenario(const Scenario& venue, const Team& kicking, const Team& keeping);

/// The SHA-256 digests of every file a team's trials read of it (the team file, its
/// table, thresholds, profile, colour files and the keeper's files), as one digest.
std::string team_digest(const Team& team);

}  // namespace spotkick::sim
