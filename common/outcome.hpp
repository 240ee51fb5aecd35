// How an episode ends, and the one spelling of each outcome in files and reports.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace spotkick {

/// goal, save, miss, out, timeout: decided by the referee. `error`: the episode stopped on
/// numerical trouble or could not run. `stopped`: the caller ended it before a decision
/// (EpisodeOptions::max_ticks); never in a batch's results.
enum class Outcome { goal, save, miss, out, timeout, error, stopped };

std::string to_string(Outcome o);
/// The outcome spelled NAME, if any.
std::optional<Outcome> outcome_from_string(const std::string& name);
/// The outcomes an episodes.jsonl line can carry, in report order (all but `stopped`).
const std::vector<std::string>& outcome_names();

}  // namespace spotkick
