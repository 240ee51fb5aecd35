#include "robot/motion_library.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "robot/gait_generator.hpp"
#include "tests/support/source_paths.hpp"

namespace spotkick::robot {
namespace {

namespace fs = std::filesystem;

const std::string kSource = SPOTKICK_SOURCE_DIR;
const std::string kKicker = kSource + "/assets/robot/kicker.urdf";
const std::string kMotions = kSource + "/assets/motions";

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A scratch copy of assets/motions that a test may break.
std::string copy_of_motions(const std::string& name) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("motions_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator(kMotions))
    if (e.path().extension() == ".yaml") fs::copy_file(e.path(), dir / e.path().filename());
  return dir.string();
}

// The InputError message of loading DIR against MODEL, or "" when it loads.
std::string error_of(const std::string& dir, const RobotModel& model) {
  try {
    MotionLibrary::load(dir, model);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MotionLibrary, ShippedFolderHasEveryMotionThePlayersAsk) {
  const RobotModel m = RobotModel::load(kKicker);
  const MotionLibrary lib = MotionLibrary::load(kMotions, m);
  // One motion per generated name, in that order (the header's promise).
  ASSERT_EQ(lib.motions().size(), generated_motion_names().size());
  for (size_t i = 0; i < lib.motions().size(); ++i)
    EXPECT_EQ(lib.motions()[i].name, generated_motion_names()[i]);
  // What the gait player plays: the kicker's kicks and the keeper's dives.
  const std::pair<const char*, MotionKind> played[] = {
      {"kick_left", MotionKind::kick}, {"kick_right", MotionKind::kick},
      {"dive_left", MotionKind::dive}, {"dive_right", MotionKind::dive},
      {"stand", MotionKind::stand},    {"walk_forward", MotionKind::walk}};
  for (const auto& [name, kind] : played) {
    const Motion& mo = lib.get(name);
    EXPECT_EQ(mo.name, name);
    EXPECT_EQ(mo.kind, kind) << name;
    // assets/motions/README.md: stand is one key (a pose), the others play over time.
    if (kind == MotionKind::stand)
      EXPECT_EQ(mo.keys.size(), 1u);
    else
      EXPECT_GT(mo.duration_s(), 0.0) << name;
  }
  // kick(foot) is get() of the foot's kick, the same object.
  EXPECT_EQ(&lib.kick(Foot::left), &lib.get("kick_left"));
  EXPECT_EQ(&lib.kick(Foot::right), &lib.get("kick_right"));
  // A left kick moves the left leg: its joints are the model's, by name.
  const Motion& kl = lib.kick(Foot::left);
  for (size_t j = 0; j < kl.joints.size(); ++j)
    EXPECT_EQ(kl.joints[j], m.joint_index(kl.joint_names[j])) << kl.joint_names[j];
}

TEST(MotionLibrary, UnknownNameIsAnInputErrorNamingIt) {
  const MotionLibrary lib = MotionLibrary::generated(RobotModel::load(kKicker));
  try {
    lib.get("moonwalk");
    FAIL() << "found a motion that does not exist";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "motion library: no motion 'moonwalk'");
  }
  EXPECT_THROW(lib.get("kick"), InputError);  // no prefix match
}

TEST(MotionLibrary, FolderMissingAMotionIsAnInputErrorNamingTheFile) {
  const RobotModel m = RobotModel::load(kKicker);
  const std::string dir = copy_of_motions("missing");
  EXPECT_EQ(error_of(dir, m), "");  // the copy itself is complete
  fs::remove(fs::path(dir) / "dive_right.yaml");
  const std::string e = error_of(dir, m);
  EXPECT_NE(e.find(dir + "/dive_right.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("no such file"), std::string::npos) << e;
  fs::remove_all(dir);
}

TEST(MotionLibrary, MotionsAreCheckedAgainstTheUrdfsJoints) {
  const RobotModel m = RobotModel::load(kKicker);
  // A motion naming a joint the robot does not have.
  std::string dir = copy_of_motions("bad_joint");
  const std::string path = dir + "/kick_left.yaml";
  std::string text = read(path);
  const size_t at = text.find("joints: [l_hip_yaw,");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 19, "joints: [l_hip_yow,");
  std::ofstream(path, std::ios::binary) << text;
  std::string e = error_of(dir, m);
  EXPECT_NE(e.find("kick_left.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown joint 'l_hip_yow'"), std::string::npos) << e;
  fs::remove_all(dir);
  // The shipped motions against a robot whose knee is called otherwise: the first file
  // driving l_knee (stand, the first loaded) is refused.
  std::string urdf = read(kKicker);
  const size_t knee = urdf.find("joint name=\"l_knee\"");
  ASSERT_NE(knee, std::string::npos);
  urdf.replace(knee, 19, "joint name=\"l_kneo\"");
  const std::string other =
      ::testing::TempDir() + "/kicker_" + std::to_string(::getpid()) + ".urdf";
  std::ofstream(other, std::ios::binary) << urdf;
  e = error_of(kMotions, RobotModel::load(other));
  EXPECT_NE(e.find("stand.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown joint 'l_knee'"), std::string::npos) << e;
  fs::remove(other);
}

}  // namespace
}  // namespace spotkick::robot
