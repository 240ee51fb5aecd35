#include "behavior/penalty_behavior.hpp"

#include "behavior/options/adjust_direction.hpp"
#include "behavior/options/adjust_foot.hpp"
#include "behavior/options/approach_ball.hpp"
#include "behavior/options/find_ball.hpp"
#include "behavior/options/shoot.hpp"
#include "common/error.hpp"

namespace spotkick::behavior {

namespace {

// The options (child machines) by the name a table's `option:` gives.
std::unique_ptr<Option> make_option(const std::string& name) {
  if (name == "find_ball") return std::make_unique<FindBall>();
  if (name == "approach_ball") return std::make_unique<ApproachBall>();
  if (name == "adjust_direction") return std::make_unique<AdjustDirection>();
  if (name == "adjust_foot") return std::make_unique<AdjustFoot>();
  if (name == "shoot") return std::make_unique<Shoot>();
  if (name == "done") return std::make_unique<Done>();
  return nullptr;
}

// A state without `option:` runs the option of the paper's state of that id (q0..q5).
std::string default_option(const std::string& state_id) {
  static const char* const paper[] = {"find_ball",   "approach_ball", "adjust_direction",
                                      "adjust_foot", "shoot",         "done"};
  for (int i = 0; i < 6; ++i)
    if (state_id == "q" + std::to_string(i)) return paper[i];
  return "";
}

std::string option_names_list() {
  return "options: find_ball, approach_ball, adjust_direction, adjust_foot, shoot, done";
}

}  // namespace

PenaltyBehavior::PenaltyBehavior(const Automaton& automaton, FieldInfo field, BehaviorParams params)
    : automaton_(automaton),
      field_(field),
      params_(params),
      symbolizer_(automaton, params),
      state_(automaton.initial()) {
  const std::vector<AutomatonState>& states = automaton.states();
  for (size_t i = 0; i < states.size(); ++i) {
    const bool named = !states[i].option.empty();
    const std::string option = named ? states[i].option : default_option(states[i].id);
    options_.push_back(make_option(option));
    if (!options_.back()) {
      const std::string key = "states[" + std::to_string(i) + "]." + (named ? "option" : "id");
      throw_input_error(automaton.source(), states[i].line, key,
                        (named ? "unknown option '" + option + "'"
                               : "state '" + states[i].id + "' names no option") +
                            " (" + option_names_list() + ")");
    }
  }
  // A letter the symboliser never emits would make its transitions dead code.
  const std::vector<AutomatonLetter>& letters = automaton.letters();
  for (size_t i = 0; i < letters.size(); ++i) {
    bool emitted = false;
    for (int w = 1; w <= 7; ++w) emitted |= letters[i].id == "w" + std::to_string(w);
    if (!emitted)
      throw_input_error(
          automaton.source(), letters[i].line, "letters[" + std::to_string(i) + "].id",
          "letter '" + letters[i].id + "' is never emitted (the symboliser emits w1..w7)");
  }
  belief_.target = {field.goal_line_x_m, 0.0};
  // The posts' axes: one radius behind the line and outside the inner width (as the world
  // builds them, sim/world/pitch.hpp).
  const double post_x = field.goal_line_x_m + field.post_radius_m;
  const double post_y = field.goal_half_width_m + field.post_radius_m;
  belief_.left_post = {post_x, post_y};
  belief_.right_post = {post_x, -post_y};
  belief_.post_radius_m = field.post_radius_m;
  belief_.configure(params_.belief);
  belief_.lost_frames = params_.lost_frames;
}

void PenaltyBehavior::set_aim(std::optional<double> aim_y_m) {
  belief_.aim_override_m = aim_y_m;
  if (aim_y_m && belief_.target_chosen) {
    belief_.aim_offset_m = *aim_y_m;
    belief_.target = belief_.goal_line_mid() + *aim_y_m * belief_.goal_axis();
  }
}

BehaviorOutput PenaltyBehavior::tick(const BehaviorInput& in) {
  belief_.update(in, looked_at_ball_);

  OptionContext ctx{in, belief_, params_, field_};
  if (!started_) {
    options_[state_]->enter(ctx);
    started_ = true;
  }
  const int letter = symbolizer_.letter(state_, belief_, in);
  advance_state(automaton_, letter, state_, options_, ctx);
  const OptionOutput o = options_[state_]->tick(ctx);
  looked_at_ball_ = o.looking_at_ball;

  BehaviorOutput out;
  out.motion = o.motion;
  out.head = o.head;
  out.trace.time_s = in.time_s;
  out.trace.state_path = automaton_.states()[state_].id + "/" + options_[state_]->child();
  out.trace.letter = letter >= 0 ? automaton_.letters()[letter].id : "";
  out.finished = automaton_.is_final(state_);
  out.trace.target = belief_.target;
  if (belief_.target_chosen) out.aim_y_m = belief_.aim_offset_m;
  out.trace.motion = o.motion;
  out.trace.head = o.head;
  return out;
}

}  // namespace spotkick::behavior
