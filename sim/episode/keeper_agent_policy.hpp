// The agent goalkeeper (keeper policy `agent`): the behaviour of behavior/keeper/ (its own
// ball filter, symboliser, automaton assets/behavior/keeper.yaml and options) fed by the
// percepts of its own head camera, which the episode renders at keeper.camera_rate_hz and
// runs through the paper's vision with the keeper's colour file. It reads nothing of the
// world but KeeperObservation's `frame` and its own body's state (pose, down, lying), and
// the referee's decision; the true ball in the observation is never used (a test feeds it
// garbage and checks that nothing changes).
#pragma once

#include <memory>

#include "sim/episode/keeper_policy.hpp"

namespace spotkick::sim {

std::unique_ptr<KeeperPolicy> make_agent_keeper(const KeeperDef& def, Rng rng);

/// Loads the agent's automaton and thresholds files of DEF (InputError naming file, line
/// and key) and checks that every state names a keeper option.
void check_agent_keeper_files(const KeeperDef& def);

}  // namespace spotkick::sim
