#include "sim/match/team.hpp"

#include <set>

#include "common/error.hpp"
#include "common/input_file.hpp"
#include "common/sha256.hpp"
#include "common/yaml_reader.hpp"

namespace spotkick::sim {

namespace {

// The sections a team may hold, and the kicker keys that are the team's (its start, body
// and motions are the venue's).
const std::set<std::string> kTeamKeys = {"name",    "behavior", "kicker",
                                         "profile", "colors",   "keeper"};
const std::set<std::string> kTeamKickerKeys = {"params", "profile", "policy"};

std::string list(const std::set<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

Team load_team(const std::string& path) {
  const YamlDocument doc = YamlDocument::load(path);
  YamlMap top = doc.root_map();
  for (const std::string& key : top.keys())
    if (!kTeamKeys.count(key))
      top.at(key).fail("not a team's key (" + list(kTeamKeys) +
                       "); the field, ball, camera and light are the venue's (--scenario)");
  if (!top.has("keeper"))
    top.fail("a team needs a keeper: section (keeper: {policy: none} for none)");
  if (std::optional<YamlValue> k = top.maybe("kicker")) {
    YamlMap kicker = k->as_map();
    for (const std::string& key : kicker.keys())
      if (!kTeamKickerKeys.count(key))
        kicker.at(key).fail("not a team's kicker key (" + list(kTeamKickerKeys) +
                            "); its start, body and motions are the venue's");
  }
  Team team;
  team.file = path;
  team.as_scenario = load_scenario(path);
  team.name = team.as_scenario.name;
  return team;
}

Scenario trial_scenario(const Scenario& venue, const Team& kicking, const Team& keeping) {
  Scenario s = venue;
  const Scenario& k = kicking.as_scenario;
  s.kicker.params_file = k.kicker.params_file;
  s.kicker.profile = k.kicker.profile;
  s.kicker.gait = k.kicker.gait;
  s.kicker.policy = k.kicker.policy;
  s.behavior_file = k.behavior_file;
  const bool realistic = venue.camera.realistic;
  if (!k.colors_by_camera.of(realistic).empty()) s.colors_file = k.colors_by_camera.of(realistic);
  s.keeper = keeping.as_scenario.keeper;
  s.keeper.colors_file = s.keeper.colors_by_camera.of(realistic);
  if (s.keeper.colors_file.empty()) s.keeper.colors_file = s.colors_file;
  if (!keeper_fits_goal(s.keeper, s.goal.width_m))
    throw_input_error(keeping.file, keeping.as_scenario.section_line("keeper"), "keeper.y_m",
                      "the keeper would leave the goal of " + venue.file +
                          " (|y_m| + amplitude_m > goal width / 2)");
  return s;
}

std::string team_digest(const Team& team) {
  const Scenario& s = team.as_scenario;
  std::string all = sha256_file(team.file) + sha256_file(s.behavior_file) +
                    sha256_file(s.kicker.params_file) + sha256_file(s.kicker.profile.file);
  for (const std::string* f :
       {&s.colors_by_camera.realistic, &s.colors_by_camera.ideal,
        &s.keeper.colors_by_camera.realistic, &s.keeper.colors_by_camera.ideal})
    if (!f->empty()) all += sha256_file(*f);
  if (s.keeper.script == KeeperScript::agent)
    all += sha256_file(s.keeper.behavior_file) + sha256_file(s.keeper.params_file);
  return sha256_hex(all);
}

}  // namespace spotkick::sim
