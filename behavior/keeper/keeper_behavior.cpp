#include "behavior/keeper/keeper_behavior.hpp"

#include <string>

#include "common/error.hpp"

namespace spotkick::behavior {

KeeperBehavior::KeeperBehavior(const Automaton& automaton, FieldInfo field, KeeperParams params)
    : automaton_(automaton),
      field_(field),
      params_(params),
      symbolizer_(automaton, params, field),
      belief_(params),
      state_(automaton.initial()) {
  const std::vector<AutomatonState>& states = automaton.states();
  for (size_t i = 0; i < states.size(); ++i) {
    options_.push_back(make_keeper_option(states[i].option));
    if (!options_.back())
      throw_input_error(automaton.source(), states[i].line,
                        "states[" + std::to_string(i) + "].option",
                        "unknown keeper option '" + states[i].option +
                            "' (options: " + keeper_option_names() + ")");
  }
  const std::vector<AutomatonLetter>& letters = automaton.letters();
  for (size_t i = 0; i < letters.size(); ++i) {
    bool known = false;
    for (int k = 1; k <= KeeperSymbolizer::kLetters; ++k)
      known |= letters[i].id == "k" + std::to_string(k);
    if (!known)
      throw_input_error(
          automaton.source(), letters[i].line, "letters[" + std::to_string(i) + "].id",
          "letter '" + letters[i].id + "' is never emitted (the keeper's symboliser emits k1..k8)");
  }
}

KeeperOutput KeeperBehavior::tick(const KeeperInput& in) {
  belief_.update(in, field_);
  const KeeperContext ctx{in, belief_, params_, field_};
  if (!started_) {
    options_[state_]->enter(ctx);
    started_ = true;
  }
  const int letter = symbolizer_.letter(state_, belief_, in);
  advance_state(automaton_, letter, state_, options_, ctx);
  KeeperOutput out;
  out.action = options_[state_]->tick(ctx);
  out.trace.time_s = in.time_s;
  out.trace.state_path = automaton_.states()[state_].id + "/" + options_[state_]->child();
  out.trace.letter = letter >= 0 ? automaton_.letters()[letter].id : "";
  out.trace.target = {field_.goal_line_x_m,
                      out.action.dive ? out.action.dive_to_y_m : out.action.target_y_m};
  out.trace.head = out.action.head;
  if (out.action.dive) out.trace.motion.kind = robot::MotionRequest::Kind::dive;
  out.trace.fallen = in.down;
  return out;
}

}  // namespace spotkick::behavior
