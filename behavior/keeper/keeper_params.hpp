// Reads the agent keeper's thresholds (assets/behavior/keeper_params.yaml); every key optional
// (defaults: KeeperParams), unknown keys and values out of range are InputErrors naming
// file, line and key.
#pragma once

#include <string>

#include "behavior/keeper/keeper_types.hpp"

namespace spotkick::behavior {

KeeperParams load_keeper_params(const std::string& path);
KeeperParams parse_keeper_params(const std::string& text, const std::string& file_name);

}  // namespace spotkick::behavior
