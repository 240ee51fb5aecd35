// The shot map: the goal mouth seen from the field, one panel per scenario; each crossing
// point a dot coloured by outcome, each ball that ended short (saved and kept out, stopped)
// a cross where it ended; the keeper's position at each shot as a tick under the goal line;
// labelled axes (metres).
#pragma once

#include <string>
#include <vector>

#include "sim/analysis/stats.hpp"

namespace spotkick::sim {

/// Draws RECORDS (all scenarios together) for a goal GOAL_WIDTH_M x GOAL_HEIGHT_M into a PNG
/// at PATH; throws InputError when it cannot be written.
void write_shot_map(const std::vector<EpisodeRecord>& records, double goal_width_m,
                    double goal_height_m, const std::string& path, const std::string& title);

}  // namespace spotkick::sim
