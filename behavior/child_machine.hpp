// What every option (the kicker's, behavior/option.hpp, and the keeper's,
// behavior/keeper/keeper_option.hpp) shares: the child state it is in, since when, and the
// child it starts in; and the one step of a behaviour's top level that moves along the
// automaton and enters the new state's option.
#pragma once

#include <string>
#include <utility>

#include "behavior/automaton.hpp"

namespace spotkick::behavior {

class ChildMachine {
 public:
  explicit ChildMachine(std::string initial_child) : initial_(std::move(initial_child)) {}

  const std::string& child() const { return child_; }
  /// Seconds since the current child state was entered.
  double child_time(double now) const { return now - child_since_; }
  /// Switches the child state (public so tests can start an option in any child state).
  void go(const std::string& child, double now) {
    child_ = child;
    child_since_ = now;
  }

 protected:
  /// Back to the initial child (when the top-level state becomes active).
  void restart(double now) { go(initial_, now); }

 private:
  std::string initial_;
  std::string child_;
  double child_since_ = 0.0;
};

/// LETTER (an automaton index, or -1 for none) moves STATE along AUTOMATON; a new state's
/// option (OPTIONS[state], pointers) is entered with CTX.
template <class Options, class Context>
void advance_state(const Automaton& automaton, int letter, int& state, Options& options,
                   const Context& ctx) {
  if (letter < 0) return;
  const int next = automaton.next(state, letter);
  if (next == state) return;
  state = next;
  options[state]->enter(ctx);
}

}  // namespace spotkick::behavior
