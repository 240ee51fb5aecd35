#include "robot/motion_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "common/error.hpp"
#include "tests/support/source_paths.hpp"

namespace spotkick::robot {
namespace {

const std::string kKicker = std::string(SPOTKICK_SOURCE_DIR) + "/assets/robot/kicker.urdf";
constexpr double kDeg = M_PI / 180.0;

// A small valid kick over two joints; tests break one line of it.
const char* kGood = R"(name: tiny
kind: kick
interpolation: linear
pelvis_height_m: 0.23
joints: [r_knee, r_hip_pitch]
keys:
  - {duration_ms: 0, angles_deg: [10, -5]}
  - {duration_ms: 100, angles_deg: [30, -25], swing: true}
  - {duration_ms: 200, angles_deg: [10, -5]}
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// The InputError message of parsing TEXT, or "" when it parses.
std::string error_of(const std::string& text, const RobotModel& m) {
  try {
    parse_motion(text, "motions/tiny.yaml", m);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MotionFile, ParsesDegreesAndMillisecondsIntoSi) {
  const RobotModel m = RobotModel::load(kKicker);
  const Motion mo = parse_motion(kGood, "tiny.yaml", m);
  EXPECT_EQ(mo.name, "tiny");
  EXPECT_EQ(mo.kind, MotionKind::kick);
  ASSERT_EQ(mo.joints.size(), 2u);
  EXPECT_EQ(mo.joints[0], m.joint_index("r_knee"));
  ASSERT_EQ(mo.keys.size(), 3u);
  EXPECT_NEAR(mo.keys[1].duration_s, 0.1, 1e-12);
  EXPECT_NEAR(mo.keys[1].angles_rad[0], 30 * kDeg, 1e-12);
  EXPECT_TRUE(mo.keys[1].swing);
  EXPECT_NEAR(mo.duration_s(), 0.3, 1e-12);
  EXPECT_NEAR(mo.duration_s(2.0), 0.4, 1e-12);
}

TEST(MotionFile, SamplesLinearlySmoothlyAndStretchesSwingKeys) {
  const RobotModel m = RobotModel::load(kKicker);
  Motion mo = parse_motion(kGood, "tiny.yaml", m);
  JointAngles q(m.joints().size(), 0.0);
  const int knee = m.joint_index("r_knee");
  mo.sample(0.05, 1.0, q);
  EXPECT_NEAR(q[knee], 20 * kDeg, 1e-12);
  mo.sample(0.1, 2.0, q);  // swing stretched to 200 ms: half way
  EXPECT_NEAR(q[knee], 20 * kDeg, 1e-12);
  mo.sample(9.0, 1.0, q);  // clamped to the last key
  EXPECT_NEAR(q[knee], 10 * kDeg, 1e-12);
  mo.interpolation = Interpolation::smooth;
  mo.sample(0.025, 1.0, q);  // ease(0.25) = 0.1464...
  EXPECT_NEAR(q[knee], (10 + 20 * (0.5 - 0.5 * std::cos(M_PI * 0.25))) * kDeg, 1e-12);
  EXPECT_EQ(q[m.joint_index("l_knee")], 0.0);  // joints not listed are not driven
}

TEST(MotionFile, UnknownJointNamesFileLineKeyAndValue) {
  const RobotModel m = RobotModel::load(kKicker);
  const std::string e = error_of(replace(kGood, "r_hip_pitch]", "r_hip_pich]"), m);
  EXPECT_NE(e.find("motions/tiny.yaml:5"), std::string::npos) << e;
  EXPECT_NE(e.find("joints[1]"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown joint 'r_hip_pich'"), std::string::npos) << e;
}

TEST(MotionFile, AngleOutsideLimitsNamesJointAndValue) {
  const RobotModel m = RobotModel::load(kKicker);
  const std::string e = error_of(replace(kGood, "[30, -25]", "[150, -25]"), m);
  EXPECT_NE(e.find("motions/tiny.yaml:8"), std::string::npos) << e;
  EXPECT_NE(e.find("keys[1].angles_deg[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("r_knee = '150' deg outside its limits [0.000, 140.000]"), std::string::npos)
      << e;
}

TEST(MotionFile, BadDurationsAreErrors) {
  const RobotModel m = RobotModel::load(kKicker);
  std::string e = error_of(replace(kGood, "duration_ms: 100", "duration_ms: -5"), m);
  EXPECT_NE(e.find("tiny.yaml:8: key 'keys[1].duration_ms': duration '-5' ms"), std::string::npos)
      << e;
  e = error_of(replace(kGood, "duration_ms: 100", "duration_ms: 0"), m);
  EXPECT_NE(e.find("keys[1].duration_ms"), std::string::npos) << e;
  e = error_of(replace(kGood, "duration_ms: 0,", "duration_ms: 20,"), m);
  EXPECT_NE(e.find("first key's duration must be 0 ms, got '20'"), std::string::npos) << e;
  e = error_of(replace(kGood, "duration_ms: 200", "duration_ms: soon"), m);
  EXPECT_NE(e.find("expected a number, got 'soon'"), std::string::npos) << e;
}

TEST(MotionFile, UnknownKeysAndMalformedKeysAreErrors) {
  const RobotModel m = RobotModel::load(kKicker);
  std::string e = error_of(replace(kGood, "kind: kick", "kind: kick\nspeed: 3"), m);
  EXPECT_NE(e.find("tiny.yaml:3: key 'speed': unknown key"), std::string::npos) << e;
  e = error_of(replace(kGood, "swing: true", "swng: true"), m);
  EXPECT_NE(e.find("key 'keys[1].swng': unknown key"), std::string::npos) << e;
  e = error_of(replace(kGood, "[10, -5]}\n  - {duration_ms: 100", "[10]}\n  - {duration_ms: 100"),
               m);
  EXPECT_NE(e.find("expected 2 angles (one per joint), got 1"), std::string::npos) << e;
  e = error_of(replace(kGood, "kind: kick", "kind: dance"), m);
  EXPECT_NE(e.find("unknown motion kind 'dance'"), std::string::npos) << e;
  e = error_of(replace(kGood, "interpolation: linear", "interpolation: cubic"), m);
  EXPECT_NE(e.find("unknown interpolation 'cubic'"), std::string::npos) << e;
  e = error_of(replace(kGood, "[r_knee, r_hip_pitch]", "[r_knee, r_knee]"), m);
  EXPECT_NE(e.find("listed twice"), std::string::npos) << e;
  e = error_of(replace(kGood, "kind: kick", "kind: walk"), m);
  EXPECT_NE(e.find("'swing' keys exist only in kicks"), std::string::npos) << e;
  e = error_of(replace(replace(kGood, "kind: kick", "kind: walk"), ", swing: true", ""), m);
  // a walk needs its step
  EXPECT_NE(e.find("key 'step': missing required key"), std::string::npos) << e;
}

TEST(MotionFile, LoadChecksOneMotionPerFile) {
  const RobotModel m = RobotModel::load(kKicker);
  const std::string path = testing::TempDir() + "/other_name.yaml";
  std::ofstream(path) << kGood;
  try {
    load_motion(path, m);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("must live in tiny.yaml"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
  EXPECT_THROW(load_motion(testing::TempDir() + "/no_such_motion.yaml", m), InputError);
}

TEST(MotionFile, FormatThenParseRoundTripsToTheWrittenPrecision) {
  const RobotModel m = RobotModel::load(kKicker);
  Motion mo = parse_motion(kGood, "tiny.yaml", m);
  mo.keys[1].angles_rad[1] = -0.1234567;
  mo.keys[2].angles_rad[1] = -1e-9;  // must not print as "-0.000"
  const std::string text = format_motion(mo, "a header\n\nover lines");
  EXPECT_EQ(text.rfind("# a header\n#\n# over lines\nname: tiny\n", 0), 0u) << text;
  EXPECT_EQ(text.find("-0.000"), std::string::npos) << text;
  const Motion back = parse_motion(text, "tiny.yaml", m);
  EXPECT_NEAR(back.keys[1].angles_rad[1], -0.1234567, 0.0005 * kDeg);
  EXPECT_TRUE(back.keys[1].swing);
  EXPECT_EQ(format_motion(back, "a header\n\nover lines"), text);
}

}  // namespace
}  // namespace spotkick::robot
