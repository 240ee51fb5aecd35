// JSON forms of episode results and trace entries (the CLI contract: README, The command line;
// docs/design.md, episodes.jsonl).
#pragma once

#include <nlohmann/json.hpp>

#include "behavior/behavior_types.hpp"
#include "sim/episode/episode.hpp"

namespace spotkick::sim {

/// {"scenario", "seed", "outcome", "sim_time_s", "time_to_shot_s", "crossing",
///  "shot_speed_mps", "trace_len", ...}; key order fixed so output is byte-stable.
nlohmann::ordered_json result_to_json(const EpisodeResult& result);

/// One trace line: {"t", "state", "letter", "target", "request", "head"}.
nlohmann::ordered_json trace_to_json(const behavior::TraceEntry& entry);

}  // namespace spotkick::sim
