#include "sim/episode/scenario.hpp"

#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>

#include "common/error.hpp"
#include "tests/support/source_paths.hpp"

namespace spotkick::sim {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_scenario(yaml, "s.yaml", ".");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, DefaultsFollowKidSizeLaws) {
  const Scenario s = parse_scenario("name: x\n", "dir/x.yaml", "dir");
  EXPECT_DOUBLE_EQ(s.field.length_m, 9.0);
  EXPECT_DOUBLE_EQ(s.field.width_m, 6.0);
  EXPECT_DOUBLE_EQ(s.goal.width_m, 2.6);
  EXPECT_DOUBLE_EQ(s.goal.height_m, 1.2);
  EXPECT_DOUBLE_EQ(s.goal.depth_m, 0.6);
  EXPECT_DOUBLE_EQ(s.ball.spot.x(), 3.0);  // 1.5 m from the goal line at x = 4.5
  EXPECT_DOUBLE_EQ(s.kicker.start.x, 2.0);
  EXPECT_DOUBLE_EQ(s.time_limit_s, 60.0);
}

TEST(Scenario, ReadsKeysAndConvertsDegrees) {
  const Scenario s = parse_scenario(
      "kicker: {start: [1.0, 0.5, 90]}\nkeeper: {script: sway, amplitude_m: 0.4, phase_deg: 180}\n"
      "camera: {width: 640, height: 480, hfov_deg: 90}\ncolors: c.yaml\n",
      "d/s.yaml", "d");
  EXPECT_NEAR(s.kicker.start.yaw, M_PI / 2, 1e-12);
  EXPECT_NEAR(s.keeper.phase_rad, M_PI, 1e-12);
  EXPECT_EQ(s.keeper.script, KeeperScript::sway);
  EXPECT_NEAR(s.camera.hfov_rad, M_PI / 2, 1e-12);
  EXPECT_EQ(s.colors_file, "d/c.yaml");
  EXPECT_EQ(s.name, "s");
}

TEST(Scenario, BadInputNamesFileLineAndKey) {
  EXPECT_EQ(error_of("field:\n  lenght_m: 9\n"), "s.yaml:2: key 'field.lenght_m': unknown key");
  EXPECT_EQ(error_of("bogus: 1\n"), "s.yaml:1: key 'bogus': unknown key");
  EXPECT_EQ(error_of("ball:\n  radius_m: -0.1\n"),
            "s.yaml:2: key 'ball.radius_m': value '-0.1' outside [0.01, 1]");
  // The list names every registered policy (other tests in this binary register more).
  EXPECT_EQ(error_of("keeper: {script: dance}\n")
                .rfind("s.yaml:1: key 'keeper.script': unknown keeper script 'dance' (none, agent, "
                       "dive, random_walk, static, sway",
                       0),
            0u);
  EXPECT_NE(error_of("keeper: {y_m: 2.0}\n").find("keeper would leave the goal"),
            std::string::npos);
  EXPECT_NE(error_of("ball: {spot: [9, 0]}\n").find("ball spot is off the field"),
            std::string::npos);
  EXPECT_NE(error_of("camera: {width: abc}\n").find("expected an integer, got 'abc'"),
            std::string::npos);
  EXPECT_NE(error_of("field: [1, 2\n").find("YAML syntax error"), std::string::npos);
}

// The keeper keys of a scenario file, with their unit conversion and default
// (assets/scenarios/README.md).
struct KeeperKey {
  const char* key;
  double KeeperDef::*field;
  double scale;  // file unit -> SI
  double fallback;
};
const KeeperKey kKeeperKeys[] = {{"y_m", &KeeperDef::y_m, 1.0, 0.0},
                                 {"amplitude_m", &KeeperDef::amplitude_m, 1.0, 0.6},
                                 {"period_s", &KeeperDef::period_s, 1.0, 4.0},
                                 {"phase_deg", &KeeperDef::phase_rad, M_PI / 180.0, 0.0},
                                 {"speed_mps", &KeeperDef::speed_mps, 1.0, 0.2},
                                 {"reaction_delay_s", &KeeperDef::reaction_delay_s, 1.0, 0.3},
                                 {"max_speed_mps", &KeeperDef::max_speed_mps, 1.0, 0.3},
                                 {"noise_m", &KeeperDef::noise_m, 1.0, 0.05},
                                 {"dive_speed_mps", &KeeperDef::dive_speed_mps, 1.0, 1.5},
                                 {"reaction_jitter_s", &KeeperDef::reaction_jitter_s, 1.0, 0.0}};

// One shipped file's scenario S against the file Y read by yaml-cpp; counts the keys the
// file declares into DECLARED.
void expect_scenario_matches(const Scenario& s, const YAML::Node& y,
                             const std::filesystem::path& path, int& declared) {
  static const std::map<std::string, KeeperScript> scripts = {
      {"none", KeeperScript::none},
      {"static", KeeperScript::static_pose},
      {"sway", KeeperScript::sway},
      {"random_walk", KeeperScript::random_walk},
      {"track_ball", KeeperScript::track_ball},
      {"dive", KeeperScript::dive},
      {"agent", KeeperScript::agent}};
  const auto has = [&](const char* section, const char* key) {
    const bool h = y[section] && y[section][key];
    declared += h;
    return h;
  };
  EXPECT_EQ(s.name, y["name"] ? y["name"].as<std::string>() : path.stem().string());
  EXPECT_DOUBLE_EQ(s.time_limit_s, y["time_limit_s"] ? y["time_limit_s"].as<double>() : 60.0);
  // The ball lies on the penalty mark unless the file moves it; the kicker starts 1 m behind it.
  Eigen::Vector2d spot(0.5 * s.field.length_m - s.field.penalty_mark_m, 0.0);
  if (has("ball", "spot"))
    spot = {y["ball"]["spot"][0].as<double>(), y["ball"]["spot"][1].as<double>()};
  EXPECT_DOUBLE_EQ(s.ball.spot.x(), spot.x());
  EXPECT_DOUBLE_EQ(s.ball.spot.y(), spot.y());
  Eigen::Vector3d start(spot.x() - 1.0, spot.y(), 0.0);
  if (has("kicker", "start"))
    start = {y["kicker"]["start"][0].as<double>(), y["kicker"]["start"][1].as<double>(),
             y["kicker"]["start"][2].as<double>() * M_PI / 180.0};
  EXPECT_DOUBLE_EQ(s.kicker.start.x, start.x());
  EXPECT_DOUBLE_EQ(s.kicker.start.y, start.y());
  EXPECT_DOUBLE_EQ(s.kicker.start.yaw, start.z());
  EXPECT_EQ(s.keeper.script,
            scripts.at(has("keeper", "script")   ? y["keeper"]["script"].as<std::string>()
                       : has("keeper", "policy") ? y["keeper"]["policy"].as<std::string>()
                                                 : "static"));
  if (has("keeper", "camera_rate_hz")) {
    EXPECT_DOUBLE_EQ(s.keeper.camera_rate_hz, y["keeper"]["camera_rate_hz"].as<double>());
  }
  for (const KeeperKey& k : kKeeperKeys) {
    const double want =
        (has("keeper", k.key) ? y["keeper"][k.key].as<double>() : k.fallback) * k.scale;
    EXPECT_NEAR(s.keeper.*k.field, want, 1e-12) << "keeper." << k.key;
  }
  EXPECT_EQ(s.lighting.profile,
            has("lighting", "profile") ? y["lighting"]["profile"].as<std::string>() : "uniform");
  // A relative colour file resolves against the scenario's folder.
  // One colour file, or one per camera model (the shipped camera is the realistic one).
  const YAML::Node named =
      y["colors"] && y["colors"].IsMap() ? y["colors"]["realistic"] : y["colors"];
  const bool white =
      y["scene"] && y["scene"]["goals"] && y["scene"]["goals"].as<std::string>() == "white";
  EXPECT_EQ(s.scene.white_goals, white);
  const std::filesystem::path colors = named ? path.parent_path() / named.as<std::string>()
                                             : std::filesystem::path(SPOTKICK_SOURCE_DIR) /
                                                   "assets/colors" /
                                                   (white ? "white_goals.yaml" : "default.yaml");
  EXPECT_EQ(std::filesystem::weakly_canonical(s.colors_file),
            std::filesystem::weakly_canonical(colors));
  EXPECT_TRUE(std::filesystem::is_regular_file(s.colors_file)) << s.colors_file;
}

// The robot profile: kidsize unless the scenario names another; its keys overridable in
// the scenario's profile: section; the gait the episode plays is the profile's.
TEST(Scenario, TheAgentKeepersCameraAndFilesAreItsOwnAndRefusedForAScript) {
  const Scenario a = parse_scenario(
      "keeper: {policy: agent, camera_rate_hz: 15, colors: {realistic: k.yaml, ideal: i.yaml},"
      " behavior: b.yaml, params: p.yaml}\n",
      "dir/s.yaml", "dir");
  EXPECT_EQ(a.keeper.script, KeeperScript::agent);
  EXPECT_EQ(a.keeper.camera_rate_hz, 15.0);
  EXPECT_EQ(a.keeper.colors_file, "dir/k.yaml");  // the realistic camera's
  EXPECT_EQ(a.keeper.behavior_file, "dir/b.yaml");
  EXPECT_EQ(a.keeper.params_file, "dir/p.yaml");
  ScenarioOverrides ideal;
  ideal.camera_model = "ideal";
  EXPECT_EQ(parse_scenario("keeper: {policy: agent, colors: {realistic: k.yaml, ideal: i.yaml}}\n",
                           "dir/s.yaml", "dir", ideal)
                .keeper.colors_file,
            "dir/i.yaml");
  // Without keeper.colors it sees with the scenario's colour file.
  const Scenario plain = parse_scenario("keeper: {policy: agent}\n", "dir/s.yaml", "dir");
  EXPECT_EQ(plain.keeper.colors_file, plain.colors_file);
  EXPECT_EQ(error_of("keeper: {policy: dive, camera_rate_hz: 15}\n"),
            "s.yaml:1: key 'keeper.camera_rate_hz': only the agent keeper (policy: agent) has a "
            "camera and files of its own, not 'dive'");
  EXPECT_EQ(error_of("keeper: {policy: agent, camera_rate_hz: 0.5}\n"),
            "s.yaml:1: key 'keeper.camera_rate_hz': value '0.5' outside [1, 240]");
  EXPECT_EQ(error_of("keeper: {policy: agent, colors: {thermal: t.yaml}}\n"),
            "s.yaml:1: key 'keeper.colors.thermal': unknown key");
}

TEST(Scenario, RobotProfileByNameWithOverrides) {
  const Scenario plain = parse_scenario("name: x\n", "x.yaml", ".");
  EXPECT_EQ(plain.kicker.profile.name, "kidsize");
  EXPECT_NEAR(plain.kicker.gait.kick_direction_sd_rad, 5.0 * M_PI / 180.0, 1e-12);
  const Scenario ideal = parse_scenario("kicker: {profile: ideal}\n", "x.yaml", ".");
  EXPECT_EQ(ideal.kicker.profile.name, "ideal");
  EXPECT_EQ(ideal.kicker.gait.kick_direction_sd_rad, 0.0);
  const Scenario over = parse_scenario(
      "kicker: {profile: ideal}\nprofile:\n  kick: {speed_rel_sd: 0.2}\n  gait: {slip_sigma: "
      "0.1}\n",
      "x.yaml", ".");
  EXPECT_EQ(over.kicker.profile.name, "ideal");
  EXPECT_DOUBLE_EQ(over.kicker.gait.kick_speed_rel_sd, 0.2);
  EXPECT_DOUBLE_EQ(over.kicker.gait.slip_sigma, 0.1);
  EXPECT_EQ(over.kicker.gait.kick_direction_sd_rad, 0.0);
}

TEST(Scenario, RobotProfileErrorsNameTheKey) {
  EXPECT_EQ(error_of("kicker: {profile: nao}\n"),
            "s.yaml:1: key 'kicker.profile': unknown profile 'nao' (shipped: ideal, kidsize; or "
            "a path to a .yaml file)");
  EXPECT_EQ(error_of("profile:\n  kick: {direction_sd_deg: 45}\n"),
            "s.yaml:2: key 'profile.kick.direction_sd_deg': value '45' outside [0, 30]");
  EXPECT_EQ(error_of("profile:\n  name: other\n"), "s.yaml:2: key 'profile.name': unknown key");
  EXPECT_EQ(error_of("kicker: {slip_sigma: 0.1}\n"),
            "s.yaml:1: key 'kicker.slip_sigma': moved to the robot profile: give it as profile: "
            "{gait: {slip_sigma: ...}}");
}

// Every shipped file against what it declares, read independently with yaml-cpp (not the
// project's reader); keys a file leaves out must take the defaults of assets/scenarios/README.md.
TEST(Scenario, ShippedScenariosLoad) {
  const std::filesystem::path dir = std::filesystem::path(SPOTKICK_SOURCE_DIR) / "assets/scenarios";
  int files = 0, declared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    Scenario s;
    ASSERT_NO_THROW(s = load_scenario(entry.path().string()));
    expect_scenario_matches(s, YAML::LoadFile(entry.path().string()), entry.path(), declared);
    ++files;
  }
  EXPECT_GE(files, 10);     // the ten scenarios of the README's table
  EXPECT_GE(declared, 20);  // and the comparisons above saw the keys the files declare
}

}  // namespace
}  // namespace spotkick::sim

namespace spotkick::sim {
namespace {

TEST(Scenario, TheRealisticCameraIsTheDefaultAndIdealRestoresTheFlatPinhole) {
  const Scenario s = parse_scenario("name: x\n", "dir/x.yaml", "dir");
  EXPECT_TRUE(s.camera.realistic);
  EXPECT_FALSE(s.camera.distortion.is_zero());
  EXPECT_DOUBLE_EQ(s.camera.latency_s, 1.0 / 30.0);  // one frame
  EXPECT_GT(s.camera.drop_rate, 0.0);
  EXPECT_NE(s.colors_file.find("colors/default.yaml"), std::string::npos);
  EXPECT_EQ(s.camera.intrinsics().distortion.k1, s.camera.distortion.k1);
  const Scenario ideal =
      parse_scenario("name: x\ncamera: {model: ideal, noise_sigma: 2}\n", "dir/x.yaml", "dir");
  EXPECT_FALSE(ideal.camera.realistic);
  EXPECT_TRUE(ideal.camera.distortion.is_zero());
  EXPECT_EQ(ideal.camera.latency_s, 0.0);
  EXPECT_EQ(ideal.camera.drop_rate, 0.0);
  EXPECT_EQ(ideal.camera.noise_sigma, 2.0);
  EXPECT_NE(ideal.colors_file.find("colors/ideal.yaml"), std::string::npos);
  // A colour file per model; --camera switches the model and so the file.
  const std::string both = "name: x\ncolors: {realistic: r.yaml, ideal: i.yaml}\n";
  EXPECT_EQ(parse_scenario(both, "dir/x.yaml", "dir").colors_file, "dir/r.yaml");
  ScenarioOverrides flat;
  flat.camera_model = "ideal";
  const Scenario switched = parse_scenario(both, "dir/x.yaml", "dir", flat);
  EXPECT_FALSE(switched.camera.realistic);
  EXPECT_TRUE(switched.camera.distortion.is_zero());
  EXPECT_EQ(switched.colors_file, "dir/i.yaml");
  flat.camera_model = "fisheye";
  EXPECT_THROW(parse_scenario(both, "dir/x.yaml", "dir", flat), InputError);
  EXPECT_THROW(parse_scenario("name: x\ncolors: {realistic: r.yaml, infrared: i.yaml}\n",
                              "dir/x.yaml", "dir"),
               InputError);
}

// The look follows the camera model unless scene.look says otherwise; the plain look has
// only the goal colour; white goals pick the white-goal colour file of the camera model.
TEST(Scenario, TheSceneLookFollowsTheCameraAndWhiteGoalsPickTheirColourFile) {
  const Scenario real = parse_scenario("name: x\n", "dir/x.yaml", "dir");
  EXPECT_TRUE(real.scene.realistic);
  EXPECT_FALSE(real.scene.white_goals);
  const Scenario ideal = parse_scenario("name: x\ncamera: {model: ideal}\n", "dir/x.yaml", "dir");
  EXPECT_FALSE(ideal.scene.realistic);
  ScenarioOverrides flat;
  flat.camera_model = "ideal";
  EXPECT_FALSE(parse_scenario("name: x\n", "dir/x.yaml", "dir", flat).scene.realistic);
  EXPECT_TRUE(parse_scenario("name: x\nscene: {look: realistic}\n", "dir/x.yaml", "dir", flat)
                  .scene.realistic);
  const Scenario keys = parse_scenario(
      "name: x\nscene: {goals: white, turf_grain: 0.2, turf_patches: 0.1, stripe_contrast: 0.03,\n"
      "  stripe_width_m: 1.5, line_wear: 0.25, shadow_depth: 0.4, venue: false}\n",
      "dir/x.yaml", "dir");
  EXPECT_TRUE(keys.scene.white_goals);
  EXPECT_EQ(keys.scene.turf_grain, 0.2);
  EXPECT_EQ(keys.scene.turf_patches, 0.1);
  EXPECT_EQ(keys.scene.stripe_contrast, 0.03);
  EXPECT_EQ(keys.scene.stripe_width_m, 1.5);
  EXPECT_EQ(keys.scene.line_wear, 0.25);
  EXPECT_EQ(keys.scene.shadow_depth, 0.4);
  EXPECT_FALSE(keys.scene.venue);
  EXPECT_NE(keys.colors_file.find("colors/white_goals.yaml"), std::string::npos);
  const Scenario white_ideal = parse_scenario(
      "name: x\ncamera: {model: ideal}\nscene: {goals: white}\n", "dir/x.yaml", "dir");
  EXPECT_NE(white_ideal.colors_file.find("colors/ideal_white_goals.yaml"), std::string::npos);
  EXPECT_EQ(error_of("scene: {look: plain, line_wear: 0.2}\n"),
            "s.yaml:1: key 'scene.line_wear': a realistic look's key; the look is plain here "
            "(scene.look, or the ideal camera's default), and the plain look has only goals");
  EXPECT_EQ(error_of("scene: {goals: blue}\n"),
            "s.yaml:1: key 'scene.goals': unknown goal colour 'blue' (yellow, white)");
  EXPECT_EQ(error_of("scene: {look: photo}\n"),
            "s.yaml:1: key 'scene.look': unknown look 'photo' (realistic, plain)");
  EXPECT_NE(error_of("scene: {turf_grain: 0.5, turf_patches: 0.3, stripe_contrast: 0.3}\n")
                .find("key 'scene.stripe_contrast': turf_grain + turf_patches + stripe_contrast "
                      "must stay below 0.95"),
            std::string::npos);
  EXPECT_EQ(error_of("scene: {shadows: 1}\n"), "s.yaml:1: key 'scene.shadows': unknown key");
}

TEST(Scenario, ReadsTheRealisticCamerasKeysInTheirUnits) {
  const Scenario s = parse_scenario(
      "name: x\ncamera: {distortion: [-0.2, 0.05, 0.001, -0.002, 0.01], exposure_max_ms: 8,\n"
      "  exposure_min_ms: 1, gain_max: 4, readout_ms: 12, subframes: 5, full_well_e: 9000,\n"
      "  read_noise_e: 2.5, ae_target: 0.2, ae_time_constant_s: 0.5, auto_white_balance: false,\n"
      "  awb_time_constant_s: 2, jpeg_quality: 85, latency_ms: 50, drop_rate: 0.1, rate_hz: 25}\n"
      "lighting: {cloud: {at_s: 3, duration_s: 2, depth: 0.4}}\n",
      "dir/x.yaml", "dir");
  const SensorParams& p = s.camera.sensor;
  EXPECT_EQ(s.camera.distortion.coefficients(),
            (std::array<double, 5>{-0.2, 0.05, 0.001, -0.002, 0.01}));
  EXPECT_DOUBLE_EQ(p.exposure_max_s, 0.008);
  EXPECT_DOUBLE_EQ(p.exposure_min_s, 0.001);
  EXPECT_DOUBLE_EQ(p.readout_s, 0.012);
  EXPECT_EQ(p.subframes, 5);
  EXPECT_EQ(p.jpeg_quality, 85);
  EXPECT_FALSE(p.auto_white_balance);
  EXPECT_DOUBLE_EQ(s.camera.latency_s, 0.05);
  EXPECT_DOUBLE_EQ(s.camera.drop_rate, 0.1);
  // The cloud: full light outside it, 1 - depth at its middle.
  EXPECT_EQ(s.lighting.level_at(2.9), 1.0);
  EXPECT_NEAR(s.lighting.level_at(4.0), 0.6, 1e-12);
  EXPECT_NEAR(s.lighting.level_at(3.5), 1.0 - 0.4 * 0.5, 1e-12);
  EXPECT_EQ(s.lighting.level_at(5.1), 1.0);
}

}  // namespace
}  // namespace spotkick::sim
