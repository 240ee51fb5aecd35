// The behaviour's thresholds from a YAML file (assets/behavior/params.yaml, chosen by a
// scenario's kicker.params): sections symbolizer, kick, approach, timing, shot_planner and
// belief, units in the key names (_m, _rad, _s), every key optional (BehaviorParams'
// defaults, which equal the shipped file), unknown keys and out-of-range values refused with
// file, line, key and value.
#pragma once

#include <string>

#include "behavior/behavior_types.hpp"

namespace spotkick::behavior {

/// Reads PATH; throws InputError.
BehaviorParams load_behavior_params(const std::string& path);
/// The same from TEXT, named FILE_NAME in errors (tests, fuzzers).
BehaviorParams parse_behavior_params(const std::string& text, const std::string& file_name);

}  // namespace spotkick::behavior
