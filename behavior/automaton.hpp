// A deterministic finite automaton as data (assets/behavior/*.yaml): states, letters,
// initial state, final states and a partial transition function; a letter with no
// transition leaves the state unchanged (the paper, section 3.1).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace spotkick {
class YamlDocument;
}

namespace spotkick::behavior {

struct AutomatonState {
  std::string id;      ///< e.g. "q0"
  std::string name;    ///< e.g. "find ball"
  std::string option;  ///< the child machine that runs in it, e.g. "find_ball" (may be empty)
  int line = 0;        ///< where it is declared in the file (0: unknown)
};

struct AutomatonLetter {
  std::string id;  ///< e.g. "w1"
  std::string meaning;
  int line = 0;  ///< where it is declared in the file (0: unknown)
};

class Automaton {
 public:
  /// Loads and validates PATH (unknown state or letter, a second transition for the same
  /// state and letter, unknown keys, no final state, no transitions, no final state
  /// reachable from the initial one: InputError naming file, line and entry).
  static Automaton load(const std::string& path);
  static Automaton parse(const std::string& yaml_text, const std::string& file_name);

  /// delta(state, letter), or STATE itself when there is no transition.
  int next(int state, int letter) const;
  /// Whether delta(state, letter) is defined.
  bool has_transition(int state, int letter) const;
  /// The symbolisers' rule for which letter a tick emits when several hold: the first of
  /// PRIORITY (letter indices, highest first) that HOLDS (indexed like letters()) and has a
  /// transition from STATE, else the first that holds (it leaves the state unchanged); -1
  /// when none holds.
  int choose_letter(int state, const std::vector<int>& priority,
                    const std::vector<bool>& holds) const;
  /// The path of states read along WORD (one more entry than the word).
  std::vector<int> run(const std::vector<int>& word) const;

  int initial() const { return initial_; }
  bool is_final(int state) const;
  int state_index(const std::string& id) const;   ///< -1 when unknown
  int letter_index(const std::string& id) const;  ///< -1 when unknown
  const std::vector<AutomatonState>& states() const { return states_; }
  const std::vector<AutomatonLetter>& letters() const { return letters_; }
  size_t transition_count() const { return delta_.size(); }
  const std::string& source() const { return source_; }  ///< the file it was read from

 private:
  static Automaton from_document(const YamlDocument& doc);
  bool final_reachable() const;
  std::vector<AutomatonState> states_;
  std::vector<AutomatonLetter> letters_;
  int initial_ = 0;
  std::vector<bool> final_;
  std::map<std::pair<int, int>, int> delta_;
  std::string source_;
};

}  // namespace spotkick::behavior
