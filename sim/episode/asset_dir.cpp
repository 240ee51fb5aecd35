#include "sim/episode/asset_dir.hpp"

#include <cstdlib>
#include <filesystem>

#include "common/error.hpp"

namespace spotkick::sim {

namespace {

std::string find_asset_dir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto has_assets = [&](const fs::path& p) { return fs::is_directory(p / "robot", ec); };
  if (const char* env = std::getenv("SPOTKICK_ASSETS")) {
    if (!has_assets(env))
      throw InputError(std::string("SPOTKICK_ASSETS='") + env +
                       "': not an asset folder (no robot/ in it)");
    return fs::path(env).lexically_normal().string();
  }
  if (has_assets(SPOTKICK_ASSET_DIR)) return SPOTKICK_ASSET_DIR;
  if (has_assets(SPOTKICK_INSTALLED_ASSET_DIR)) return SPOTKICK_INSTALLED_ASSET_DIR;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path installed = exe.parent_path() / "../share/spotkick/assets";
  if (!ec && has_assets(installed)) return installed.lexically_normal().string();
  throw InputError("cannot find the spotkick assets: set SPOTKICK_ASSETS (looked in " +
                   std::string(SPOTKICK_ASSET_DIR) + ", " + SPOTKICK_INSTALLED_ASSET_DIR + " and " +
                   installed.string() + ")");
}

}  // namespace

const std::string& asset_dir() {
  static const std::string dir = find_asset_dir();
  return dir;
}

}  // namespace spotkick::sim
