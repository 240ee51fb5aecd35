#include "robot/gait_generator.hpp"
#include "robot/gait_player.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "robot/motion_library.hpp"
#include "tests/support/source_paths.hpp"

namespace spotkick::robot {
namespace {

const std::string kSource = SPOTKICK_SOURCE_DIR;
const std::string kKicker = kSource + "/assets/robot/kicker.urdf";
const std::string kMotions = kSource + "/assets/motions";
constexpr double kDeg = M_PI / 180.0;
constexpr double kFileDeg = 0.0006 * kDeg;  // files keep 3 decimals of a degree

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(GaitGenerator, SameParametersSameBytes) {
  const RobotModel m = RobotModel::load(kKicker);
  const std::vector<Motion> a = generate_motions(m), b = generate_motions(m);
  ASSERT_EQ(a.size(), generated_motion_names().size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, generated_motion_names()[i]);
    EXPECT_EQ(motion_file_text(a[i]), motion_file_text(b[i]));
  }
  GaitGenParams other;
  other.gait.step_height_m = 0.025;
  EXPECT_NE(motion_file_text(generate_motions(m, other)[1]), motion_file_text(a[1]));
}

TEST(GaitGenerator, CommittedFilesAreTheGeneratorsOutput) {
  // What `spotkick gaitgen --check` does in CI, here in the unit tests.
  const RobotModel m = RobotModel::load(kKicker);
  for (const Motion& mo : generate_motions(m))
    EXPECT_EQ(read(kMotions + "/" + mo.name + ".yaml"), motion_file_text(mo))
        << mo.name << ": run `spotkick gaitgen` from the repository root";
}

TEST(GaitGenerator, EveryMotionLoadsAndStaysWithinJointLimitsAtEveryKey) {
  const RobotModel m = RobotModel::load(kKicker);
  const MotionLibrary lib = MotionLibrary::load(kMotions, m);  // checks limits at load
  for (const Motion& mo : lib.motions()) {
    JointAngles q(m.joints().size(), 0.0);
    for (double t = 0.0; t <= mo.duration_s(1.0 / 0.3) + 1e-9; t += 0.002) {
      mo.sample(t, 1.0 / 0.3, q);
      ASSERT_EQ(first_joint_out_of_limits(m, q), -1) << mo.name << " t=" << t;
    }
  }
}

TEST(GaitGenerator, WalkOdometryIsTheLimitTimesThePeriod) {
  const RobotModel m = RobotModel::load(kKicker);
  const MotionLibrary lib = MotionLibrary::load(kMotions, m);
  const GaitParams g;
  const double T = g.step_period_s;
  EXPECT_NEAR(lib.get("walk_forward").step.dx_m, g.max_vx_mps * T, 1e-4);
  EXPECT_NEAR(lib.get("walk_backward").step.dx_m, g.min_vx_mps * T, 1e-4);
  EXPECT_NEAR(lib.get("side_left").step.dy_m, g.max_vy_mps * T, 1e-4);
  EXPECT_NEAR(lib.get("side_right").step.dy_m, -g.max_vy_mps * T, 1e-4);
  EXPECT_NEAR(lib.get("turn_left").step.dyaw_rad, g.max_omega_radps * T, 1e-3 * kDeg);
  EXPECT_NEAR(lib.get("turn_right").step.dyaw_rad, -g.max_omega_radps * T, 1e-3 * kDeg);
  for (const char* n : {"walk_forward", "side_left", "turn_right"})
    EXPECT_NEAR(lib.get(n).duration_s(), 2 * T, 1e-9) << n;
}

// The walk files record the player's analytic gait: play the player at the walk's limit with
// instant acceleration and no slip, and compare its leg angles with the file's keys.
TEST(GaitGenerator, WalkFilesDescribeThePlayersGait) {
  const RobotModel m = RobotModel::load(kKicker);
  const MotionLibrary lib = MotionLibrary::load(kMotions, m);
  GaitParams p;
  p.accel_mps2 = 1e6;
  p.slip_sigma = 0.0;
  p.slip_yaw_sigma_rad = 0.0;
  const struct {
    const char* name;
    WalkRequest v;
  } cases[] = {
      {"walk_forward", {p.max_vx_mps, 0, 0}},   {"walk_backward", {p.min_vx_mps, 0, 0}},
      {"side_left", {0, p.max_vy_mps, 0}},      {"side_right", {0, -p.max_vy_mps, 0}},
      {"turn_left", {0, 0, p.max_omega_radps}}, {"turn_right", {0, 0, -p.max_omega_radps}}};
  for (const auto& c : cases) {
    const Motion& mo = lib.get(c.name);
    GaitPlayer g(m, p, Pose2{}, Rng(1), &lib);
    MotionRequest walk;
    walk.kind = MotionRequest::Kind::walk;
    walk.walk = c.v;
    double worst = 0.0;
    int compared = 0;
    for (int i = 0; i < 3000; ++i) {
      g.step(0.002, walk, HeadRequest{});
      if (i < 1000 || !g.stepping() || g.step_phase() >= 1.0) continue;  // steady steps only
      const double t =
          (g.swing_foot() == Foot::left ? 0.0 : p.step_period_s) + g.step_phase() * p.step_period_s;
      JointAngles q = g.joint_angles();
      mo.sample(t, 1.0, q);
      for (int j : mo.joints) worst = std::max(worst, std::abs(q[j] - g.joint_angles()[j]));
      ++compared;
    }
    EXPECT_GT(compared, 1000) << c.name;
    // Linear interpolation between 10 ms keys of a smooth path: well under half a degree.
    EXPECT_LT(worst, 0.5 * kDeg) << c.name;
  }
}

TEST(GaitGenerator, StandAndKicksStartFromThePlayersStandingPose) {
  const RobotModel m = RobotModel::load(kKicker);
  const MotionLibrary lib = MotionLibrary::load(kMotions, m);
  GaitPlayer g(m, GaitParams{}, Pose2{}, Rng(1), &lib);
  for (const char* n : {"stand", "kick_left", "kick_right", "dive_left"}) {
    const Motion& mo = lib.get(n);
    for (double t : {0.0, mo.duration_s()}) {
      JointAngles q = g.joint_angles();
      mo.sample(t, 1.0, q);
      for (int j : mo.joints) EXPECT_NEAR(q[j], g.joint_angles()[j], kFileDeg) << n << " t=" << t;
    }
  }
}

TEST(GaitGenerator, ImpossibleParametersAreInputErrors) {
  const RobotModel m = RobotModel::load(kKicker);
  GaitGenParams p;
  p.kick.reach_m = 0.3;  // beyond the leg
  EXPECT_THROW(generate_motions(m, p), InputError);
  p = GaitGenParams{};
  p.walk_key_s = 0.013;  // does not divide 280 ms
  EXPECT_THROW(generate_motions(m, p), InputError);
}

TEST(MotionLibrary, FilesAndInMemoryGenerationAreTheSame) {
  const RobotModel m = RobotModel::load(kKicker);
  const MotionLibrary files = MotionLibrary::load(kMotions, m);
  const MotionLibrary made = MotionLibrary::generated(m);
  ASSERT_EQ(files.motions().size(), made.motions().size());
  for (size_t i = 0; i < made.motions().size(); ++i) {
    const Motion& a = files.motions()[i];
    const Motion& b = made.motions()[i];
    ASSERT_EQ(a.keys.size(), b.keys.size()) << a.name;
    for (size_t k = 0; k < a.keys.size(); ++k) {
      EXPECT_EQ(a.keys[k].angles_rad, b.keys[k].angles_rad) << a.name;
      EXPECT_EQ(a.keys[k].duration_s, b.keys[k].duration_s) << a.name;
    }
  }
  EXPECT_THROW(files.get("moonwalk"), InputError);
  EXPECT_THROW(MotionLibrary::load(kSource + "/no/such/dir", m), InputError);
}

}  // namespace
}  // namespace spotkick::robot
