// The agent goalkeeper's behaviour: its automaton (assets/behavior/keeper.yaml, the kicker's
// format) fed one letter per camera tick by KeeperSymbolizer, one option per state, and a
// belief built from its own percepts only (KeeperBelief). Traced like the kicker's.
#pragma once

#include <memory>
#include <vector>

#include "behavior/automaton.hpp"
#include "behavior/keeper/keeper_option.hpp"
#include "behavior/keeper/keeper_symbolizer.hpp"

namespace spotkick::behavior {

class KeeperBehavior {
 public:
  /// AUTOMATON must outlive the behaviour. Each state's `option:` must name a keeper option
  /// and each letter be one of k1..k8 (else InputError naming the table's file and line).
  KeeperBehavior(const Automaton& automaton, FieldInfo field, KeeperParams params);

  KeeperOutput tick(const KeeperInput& in);

  int state() const { return state_; }
  const KeeperBelief& belief() const { return belief_; }

 private:
  const Automaton& automaton_;
  FieldInfo field_;
  KeeperParams params_;
  KeeperSymbolizer symbolizer_;
  KeeperBelief belief_;
  std::vector<std::unique_ptr<KeeperOption>> options_;
  int state_;
  bool started_ = false;
};

}  // namespace spotkick::behavior
