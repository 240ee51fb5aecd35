// Team files: the shipped ones load and differ in what they say; a trial's scenario takes the
// kicking team's kicker and the other team's keeper and keeps the venue's; bad team files
// are errors naming file, line and key.
#include "sim/match/team.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "common/error.hpp"
#include "tests/support/source_paths.hpp"

namespace spotkick::sim {
namespace {

std::string asset(const std::string& rel) {
  return std::string(SPOTKICK_SOURCE_DIR) + "/assets/" + rel;
}

std::string write_team(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    load_team(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Team, TheShippedTeamsDifferInOneThingEachFromPaper) {
  const Team paper = load_team(asset("teams/paper.yaml"));
  const Team extended = load_team(asset("teams/extended.yaml"));
  const Team probability = load_team(asset("teams/probability.yaml"));
  const Team agent = load_team(asset("teams/agent.yaml"));
  const Team ideal = load_team(asset("teams/ideal.yaml"));
  EXPECT_EQ(paper.name, "paper");
  EXPECT_NE(extended.as_scenario.behavior_file, paper.as_scenario.behavior_file);
  EXPECT_NE(probability.as_scenario.kicker.params_file, paper.as_scenario.kicker.params_file);
  EXPECT_EQ(agent.as_scenario.keeper.script, KeeperScript::agent);
  EXPECT_EQ(paper.as_scenario.keeper.script, KeeperScript::dive);
  EXPECT_EQ(ideal.as_scenario.kicker.profile.name, "ideal");
  EXPECT_EQ(paper.as_scenario.kicker.profile.name, "kidsize");
  EXPECT_EQ(ideal.as_scenario.keeper.reaction_delay_s, paper.as_scenario.keeper.reaction_delay_s);
  EXPECT_NE(team_digest(paper), team_digest(ideal));
  EXPECT_EQ(team_digest(paper), team_digest(load_team(asset("teams/paper.yaml"))));
}

TEST(Team, ATrialTakesTheKickerOfOneTeamTheKeeperOfTheOtherAndTheVenueOfTheScenario) {
  const Scenario venue = load_scenario(asset("scenarios/spot_light.yaml"));
  const Team ideal = load_team(asset("teams/ideal.yaml"));
  const Team agent = load_team(asset("teams/agent.yaml"));
  const Scenario s = trial_scenario(venue, ideal, agent);
  EXPECT_EQ(s.kicker.profile.name, "ideal");
  EXPECT_EQ(s.behavior_file, ideal.as_scenario.behavior_file);
  EXPECT_EQ(s.keeper.script, KeeperScript::agent);
  EXPECT_EQ(s.keeper.colors_file, agent.as_scenario.keeper.colors_by_camera.realistic);
  EXPECT_EQ(s.lighting.profile, venue.lighting.profile);
  EXPECT_EQ(s.name, venue.name);
  EXPECT_EQ(s.colors_file, venue.colors_file);  // the team names no kicker colours
  // The other way round: agent's (kidsize) kicker against ideal's scripted keeper.
  const Scenario r = trial_scenario(venue, agent, ideal);
  EXPECT_EQ(r.kicker.profile.name, "kidsize");
  EXPECT_EQ(r.keeper.script, KeeperScript::dive);
  // The venue's camera model picks the keeper's colour file.
  ScenarioOverrides ideal_camera;
  ideal_camera.camera_model = "ideal";
  const Scenario flat =
      trial_scenario(load_scenario(asset("scenarios/default.yaml"), ideal_camera), ideal, agent);
  EXPECT_EQ(flat.keeper.colors_file, agent.as_scenario.keeper.colors_by_camera.ideal);
}

TEST(Team, BadTeamFilesNameTheFileLineAndKey) {
  const std::string venue_key =
      write_team("venue_key", "name: x\nkeeper: {script: sway}\ncamera: {model: ideal}\n");
  EXPECT_NE(error_of(venue_key).find("venue_key.yaml:3"), std::string::npos) << error_of(venue_key);
  EXPECT_NE(error_of(venue_key).find("camera"), std::string::npos);
  const std::string no_keeper =
      write_team("no_keeper", "name: x\nbehavior: " + asset("behavior/paper.yaml") + "\n");
  EXPECT_NE(error_of(no_keeper).find("needs a keeper"), std::string::npos) << error_of(no_keeper);
  const std::string start =
      write_team("start", "keeper: {script: sway}\nkicker: {start: [1, 0, 0]}\n");
  EXPECT_NE(error_of(start).find("kicker.start"), std::string::npos) << error_of(start);
  const std::string typo = write_team("typo", "keeper: {script: sway, amplitud_m: 0.3}\n");
  EXPECT_NE(error_of(typo).find("amplitud_m"), std::string::npos) << error_of(typo);
  EXPECT_NE(error_of(typo).find("typo.yaml:1"), std::string::npos) << error_of(typo);
  const std::string profile =
      write_team("profile", "keeper: {script: sway}\nkicker: {profile: clumsy}\n");
  EXPECT_NE(error_of(profile).find("unknown profile 'clumsy'"), std::string::npos)
      << error_of(profile);
}

TEST(Team, AKeeperThatDoesNotFitTheVenuesGoalIsAnErrorNamingTheTeam) {
  const std::string wide =
      write_team("wide", "keeper: {script: sway, y_m: 0.3, amplitude_m: 0.4}\n");
  const Team w = load_team(wide);
  Scenario venue = load_scenario(asset("scenarios/default.yaml"));
  venue.goal.width_m = 1.2;  // a narrower goal than the team file was checked against
  try {
    trial_scenario(venue, w, w);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wide.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("keeper.y_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spotkick::sim
