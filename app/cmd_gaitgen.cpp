// `spotkick gaitgen [--out DIR] [--urdf FILE] [--check]`: writes the keyframe motion files
// (robot/gait_generator.hpp) or, with --check, compares them with those on disk and exits 1
// naming every file that differs. Paths default to the shipped assets (motions/,
// robot/kicker.urdf; found like every asset, sim/episode/asset_dir.hpp), from any directory.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/commands.hpp"
#include "common/error.hpp"
#include "robot/gait_generator.hpp"
#include "robot/robot_model.hpp"
#include "sim/episode/asset_dir.hpp"

namespace spotkick::app {

namespace {

// Reads the whole of PATH into TEXT; false when it cannot be opened.
bool read_file(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return true;
}

}  // namespace

// Generates every motion and writes or checks its file.
int cmd_gaitgen(const GaitgenArgs& args) {
  const std::string dir = args.out_dir.empty() ? sim::asset_dir() + "/motions" : args.out_dir;
  const std::string urdf = args.urdf.empty() ? sim::asset_dir() + "/robot/kicker.urdf" : args.urdf;
  const robot::RobotModel model = robot::RobotModel::load(urdf);
  const std::vector<robot::Motion> motions = robot::generate_motions(model);
  if (!args.check) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw_input_error(dir, 0, "", "cannot create the folder: " + ec.message());
  }
  int differ = 0;
  for (const robot::Motion& m : motions) {
    const std::string path = dir + "/" + m.name + ".yaml";
    const std::string text = robot::motion_file_text(m);
    if (args.check) {
      std::string disk;
      if (!read_file(path, disk)) {
        std::cerr << path << ": missing (run spotkick gaitgen)\n";
        ++differ;
      } else if (disk != text) {
        std::cerr << path << ": differs from the generator's output (run spotkick gaitgen)\n";
        ++differ;
      }
      continue;
    }
    errno = 0;
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.flush();
    if (!out)
      throw_input_error(
          path, 0, "",
          std::string("cannot write: ") + (errno ? std::strerror(errno) : "stream error"));
  }
  if (args.check) {
    if (differ > 0) {
      std::cerr << "gaitgen --check: " << differ << " of " << motions.size()
                << " motion files differ in " << dir << "\n";
      return 1;
    }
    std::cout << "gaitgen --check: " << motions.size() << " motion files in " << dir
              << " are up to date\n";
    return 0;
  }
  std::cout << "gaitgen: wrote " << motions.size() << " motion files to " << dir << "\n";
  return 0;
}

}  // namespace spotkick::app
