// Motion file text -> robot::parse_motion against the shipped kicker model; an accepted
// motion is sampled over its whole duration (every angle must stay finite and in limits).
#include <cmath>
#include <memory>

#include "common/error.hpp"
#include "fuzz/fuzz_common.hpp"
#include "robot/motion_file.hpp"
#include "robot/robot_model.hpp"

namespace {
const spotkick::robot::RobotModel* model = nullptr;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  model = new spotkick::robot::RobotModel(
      spotkick::robot::RobotModel::load(spotkick::fuzz::asset("robot/kicker.urdf")));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace spotkick::robot;
  Motion m;
  try {
    m = parse_motion(spotkick::fuzz::as_text(data, size), "fuzz_motion.yaml", *model);
  } catch (const spotkick::InputError&) {
    return 0;
  }
  JointAngles q(model->joints().size(), 0.0);
  for (const double stretch : {1.0, 0.5, 2.0}) {
    const double total = m.duration_s(stretch);
    if (!std::isfinite(total) || total < 0) spotkick::fuzz::trap("motion duration not finite");
    for (int i = 0; i <= 8; ++i) {
      m.sample(total * i / 8.0, stretch, q);
      for (const int j : m.joints) {
        const Joint& joint = model->joints()[j];
        if (!std::isfinite(q[j]) || q[j] < joint.lower_rad - 1e-9 || q[j] > joint.upper_rad + 1e-9)
          spotkick::fuzz::trap("sampled angle not finite or outside the joint limits");
      }
    }
  }
  return 0;
}
