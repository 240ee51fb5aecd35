#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "behavior/automaton.hpp"
#include "behavior/keeper/keeper_behavior.hpp"
#include "behavior/penalty_behavior.hpp"
#include "common/error.hpp"

namespace spotkick::app {

int cmd_fsm_check(const std::string& table) {
  const behavior::Automaton a = behavior::Automaton::load(table);
  // The table as its behaviour uses it: an option for every state, only letters the
  // symboliser emits. A table of k letters is the agent keeper's (assets/behavior/keeper.yaml).
  const bool keeper = !a.letters().empty() && a.letters().front().id.rfind('k', 0) == 0;
  if (keeper)
    const behavior::KeeperBehavior check(a, behavior::FieldInfo{}, behavior::KeeperParams{});
  else
    const behavior::PenaltyBehavior check(a, behavior::FieldInfo{});
  std::cout << table << ": ok" << (keeper ? " (a keeper table)" : "") << ", " << a.states().size()
            << " states, " << a.letters().size() << " letters, " << a.transition_count()
            << " transitions\n";
  return 0;
}

int cmd_fsm_run(const std::string& table, const std::string& word, bool json) {
  const behavior::Automaton a = behavior::Automaton::load(table);
  std::vector<int> letters;
  std::stringstream in(word);
  std::string item;
  while (std::getline(in, item, ',')) {
    const int l = a.letter_index(item);
    if (l < 0) throw InputError("--word: unknown letter '" + item + "' in " + table);
    letters.push_back(l);
  }
  const std::vector<int> path = a.run(letters);
  nlohmann::ordered_json j;
  j["path"] = nlohmann::ordered_json::array();
  for (int s : path) j["path"].push_back(a.states()[s].id);
  j["final"] = a.is_final(path.back());
  if (json) {
    std::cout << j.dump() << std::endl;
  } else {
    for (size_t i = 0; i < path.size(); ++i)
      std::cout << (i ? " -> " : "") << a.states()[path[i]].id;
    std::cout << (a.is_final(path.back()) ? "  (accepted)\n" : "  (not accepted)\n");
  }
  return 0;
}

}  // namespace spotkick::app
