// URDF bytes -> robot::RobotModel::load. The model has no text entry point, so the bytes go
// through a temporary file (one per process). An accepted model runs forward kinematics.
#include <console_bridge/console.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "common/error.hpp"
#include "fuzz/fuzz_common.hpp"
#include "robot/kinematics.hpp"
#include "robot/robot_model.hpp"

namespace {
std::string temp_path;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);  // urdfdom's chatter
  const char* dir = std::getenv("TMPDIR");
  temp_path = std::string(dir ? dir : "/tmp") + "/spotkick_fuzz_urdf_" +
              std::to_string(::getpid()) + ".urdf";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace spotkick::robot;
  {
    std::ofstream out(temp_path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const RobotModel model = RobotModel::load(temp_path);
    const JointAngles q(model.joints().size(), 0.0);
    (void)forward_kinematics(model, q, Eigen::Isometry3d::Identity());
  } catch (const spotkick::InputError&) {
  }
  return 0;
}
