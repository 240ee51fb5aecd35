#include "behavior/automaton.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "common/yaml_reader.hpp"

namespace spotkick::behavior {

namespace {

template <typename T>
int find_id(const std::vector<T>& items, const std::string& id) {
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].id == id) return static_cast<int>(i);
  return -1;
}

// Reads a list of {id, <text_key>} entries, rejecting duplicate ids.
template <typename T>
std::vector<T> read_symbols(YamlMap& top, const std::string& key, const std::string& text_key) {
  std::vector<T> out;
  for (const YamlValue& item : top.at(key).as_list()) {
    YamlMap m = item.as_map();
    T symbol;
    symbol.line = item.line();
    symbol.id = m.get_string("id");
    if constexpr (std::is_same_v<T, AutomatonState>) {
      symbol.name = m.get_string(text_key, "");
      symbol.option = m.get_string("option", "");
    } else {
      symbol.meaning = m.get_string(text_key, "");
    }
    m.finish();
    if (symbol.id.empty()) item.fail("empty id");
    if (find_id(out, symbol.id) >= 0) item.fail("duplicate id '" + symbol.id + "'");
    out.push_back(symbol);
  }
  if (out.empty()) top.at(key).fail("must list at least one entry");
  return out;
}

}  // namespace

Automaton Automaton::load(const std::string& path) {
  return from_document(YamlDocument::load(path));
}

Automaton Automaton::parse(const std::string& yaml_text, const std::string& file_name) {
  return from_document(YamlDocument::parse(yaml_text, file_name));
}

Automaton Automaton::from_document(const YamlDocument& doc) {
  YamlMap top = doc.root_map();
  Automaton a;
  a.states_ = read_symbols<AutomatonState>(top, "states", "name");
  a.letters_ = read_symbols<AutomatonLetter>(top, "letters", "meaning");

  const YamlValue initial = top.at("initial");
  a.initial_ = a.state_index(initial.as_string());
  if (a.initial_ < 0) initial.fail("unknown state '" + initial.as_string() + "'");

  a.final_.assign(a.states_.size(), false);
  const YamlValue final_list = top.at("final");
  for (const YamlValue& f : final_list.as_list()) {
    const int s = a.state_index(f.as_string());
    if (s < 0) f.fail("unknown state '" + f.as_string() + "'");
    a.final_[s] = true;
  }
  if (std::find(a.final_.begin(), a.final_.end(), true) == a.final_.end())
    final_list.fail("no final state: an episode could never end in the table's sense");

  for (const YamlValue& t : top.at("transitions").as_list()) {
    const std::vector<YamlValue> parts = t.as_list();
    if (parts.size() != 3) t.fail("a transition is [state, letter, next state]");
    const int from = a.state_index(parts[0].as_string());
    const int letter = a.letter_index(parts[1].as_string());
    const int to = a.state_index(parts[2].as_string());
    if (from < 0) parts[0].fail("unknown state '" + parts[0].as_string() + "'");
    if (letter < 0) parts[1].fail("unknown letter '" + parts[1].as_string() + "'");
    if (to < 0) parts[2].fail("unknown state '" + parts[2].as_string() + "'");
    const auto [it, inserted] = a.delta_.emplace(std::make_pair(from, letter), to);
    if (!inserted)
      t.fail("not deterministic: a second transition for (" + parts[0].as_string() + ", " +
             parts[1].as_string() + ") -> " + parts[2].as_string() + ", already -> " +
             a.states_[it->second].id);
  }
  top.finish();  // unknown keys first: a misspelt key may be why the rest looks wrong
  const YamlValue transitions = top.at("transitions");
  if (a.delta_.empty())
    transitions.fail("no transitions: the robot would never leave " + initial.as_string());
  if (!a.final_reachable())
    final_list.fail("no final state is reachable from " + initial.as_string());
  a.source_ = doc.file();
  return a;
}

bool Automaton::final_reachable() const {
  std::vector<bool> seen(states_.size(), false);
  std::vector<int> todo{initial_};
  seen[initial_] = true;
  while (!todo.empty()) {
    const int s = todo.back();
    todo.pop_back();
    if (final_[s]) return true;
    for (const auto& [key, to] : delta_)
      if (key.first == s && !seen[to]) {
        seen[to] = true;
        todo.push_back(to);
      }
  }
  return false;
}

int Automaton::next(int state, int letter) const {
  const auto it = delta_.find({state, letter});
  return it == delta_.end() ? state : it->second;
}

int Automaton::choose_letter(int state, const std::vector<int>& priority,
                             const std::vector<bool>& holds) const {
  for (int w : priority)
    if (holds[w] && has_transition(state, w)) return w;
  for (int w : priority)
    if (holds[w]) return w;
  return -1;
}

bool Automaton::has_transition(int state, int letter) const {
  return delta_.count({state, letter}) != 0;
}

std::vector<int> Automaton::run(const std::vector<int>& word) const {
  std::vector<int> path{initial_};
  for (int letter : word) path.push_back(next(path.back(), letter));
  return path;
}

bool Automaton::is_final(int state) const { return final_.at(state); }

int Automaton::state_index(const std::string& id) const { return find_id(states_, id); }

int Automaton::letter_index(const std::string& id) const { return find_id(letters_, id); }

}  // namespace spotkick::behavior
