// Where the shipped assets (robot, motions, colours, behaviour tables) are found at run time:
// $SPOTKICK_ASSETS when set; else the source tree's assets/ this binary was built from, when it
// is still there; else the install prefix's share/spotkick/assets (as configured); else
// ../share/spotkick/assets next to the running executable (a relocated install).
#pragma once

#include <string>

namespace spotkick::sim {

/// The asset folder (no trailing slash); throws InputError saying where it looked.
const std::string& asset_dir();

}  // namespace spotkick::sim
