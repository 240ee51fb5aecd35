#include "behavior/automaton.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <map>
#include <set>
#include <utility>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "tests/support/source_paths.hpp"

namespace spotkick::behavior {
namespace {

const std::string kPaper = std::string(SPOTKICK_SOURCE_DIR) + "/assets/behavior/paper.yaml";
const std::string kExtended = std::string(SPOTKICK_SOURCE_DIR) + "/assets/behavior/extended.yaml";

std::vector<int> word(const Automaton& a, const std::vector<std::string>& ids) {
  std::vector<int> w;
  for (const std::string& id : ids) w.push_back(a.letter_index(id));
  return w;
}

std::vector<std::string> ids(const Automaton& a, const std::vector<int>& path) {
  std::vector<std::string> out;
  for (int s : path) out.push_back(a.states()[s].id);
  return out;
}

TEST(Automaton, PaperTableIsFormula4) {
  const Automaton a = Automaton::load(kPaper);
  EXPECT_EQ(a.states().size(), 6u);
  EXPECT_EQ(a.letters().size(), 7u);
  EXPECT_EQ(a.transition_count(), 10u);
  EXPECT_EQ(a.states()[a.initial()].id, "q0");
  EXPECT_TRUE(a.is_final(a.state_index("q5")));
  // Every transition of formula (4), written out independently of the file.
  const std::vector<std::array<const char*, 3>> delta = {
      {"q0", "w1", "q1"}, {"q0", "w3", "q2"}, {"q0", "w4", "q3"}, {"q1", "w2", "q0"},
      {"q1", "w3", "q2"}, {"q2", "w4", "q3"}, {"q3", "w2", "q0"}, {"q3", "w5", "q4"},
      {"q4", "w6", "q5"}, {"q4", "w7", "q5"}};
  int defined = 0;
  for (int s = 0; s < 6; ++s)
    for (int l = 0; l < 7; ++l) {
      const std::string from = a.states()[s].id, letter = a.letters()[l].id;
      std::string want = from;  // no transition: the state stays
      for (const auto& t : delta)
        if (from == t[0] && letter == t[1]) want = t[2];
      EXPECT_EQ(a.states()[a.next(s, l)].id, want) << from << " " << letter;
      defined += a.has_transition(s, l);
    }
  EXPECT_EQ(defined, 10);
}

TEST(Automaton, PaperSentenceIsAccepted) {
  const Automaton a = Automaton::load(kPaper);
  const auto path = a.run(word(a, {"w1", "w3", "w4", "w5", "w6"}));
  EXPECT_EQ(ids(a, path), (std::vector<std::string>{"q0", "q1", "q2", "q3", "q4", "q5"}));
  EXPECT_TRUE(a.is_final(path.back()));
  EXPECT_FALSE(a.is_final(a.run(word(a, {"w1", "w2"})).back()));
}

// A shipped table read with yaml-cpp directly, not through the project's loader: what the
// engine must reproduce.
struct Table {
  std::vector<std::string> states, letters;
  std::string initial;
  std::set<std::string> final;
  std::map<std::pair<std::string, std::string>, std::string> delta;
};

Table read_table(const std::string& path) {
  const YAML::Node doc = YAML::LoadFile(path);
  Table t;
  for (const auto& s : doc["states"]) t.states.push_back(s["id"].as<std::string>());
  for (const auto& l : doc["letters"]) t.letters.push_back(l["id"].as<std::string>());
  t.initial = doc["initial"].as<std::string>();
  for (const auto& f : doc["final"]) t.final.insert(f.as<std::string>());
  for (const auto& tr : doc["transitions"])
    t.delta[{tr[0].as<std::string>(), tr[1].as<std::string>()}] = tr[2].as<std::string>();
  return t;
}

class ShippedTable : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedTable, EngineMatchesTheFileReadIndependently) {
  const Table t = read_table(GetParam());
  const Automaton a = Automaton::load(GetParam());
  ASSERT_EQ(a.states().size(), t.states.size());
  ASSERT_EQ(a.letters().size(), t.letters.size());
  for (size_t s = 0; s < t.states.size(); ++s) {
    EXPECT_EQ(a.states()[s].id, t.states[s]);
    EXPECT_EQ(a.state_index(t.states[s]), static_cast<int>(s));
    // Every state, not only q0 and q5: final exactly when the file lists it.
    EXPECT_EQ(a.is_final(static_cast<int>(s)), t.final.count(t.states[s]) == 1) << t.states[s];
  }
  for (size_t l = 0; l < t.letters.size(); ++l)
    EXPECT_EQ(a.letter_index(t.letters[l]), static_cast<int>(l));
  EXPECT_EQ(a.states()[a.initial()].id, t.initial);
  EXPECT_EQ(a.transition_count(), t.delta.size());
  // Every (state, letter): the declared next state, or the state itself when none is declared.
  for (const std::string& from : t.states)
    for (const std::string& letter : t.letters) {
      const int s = a.state_index(from), l = a.letter_index(letter);
      const auto it = t.delta.find({from, letter});
      EXPECT_EQ(a.has_transition(s, l), it != t.delta.end()) << from << " " << letter;
      EXPECT_EQ(a.states()[a.next(s, l)].id, it == t.delta.end() ? from : it->second)
          << from << " " << letter;
    }
  // run() along seeded random words follows the same table from the initial state.
  Rng rng(17);
  for (int w = 0; w < 200; ++w) {
    std::vector<int> word;
    std::vector<std::string> want{t.initial};
    for (int i = 0; i < 12; ++i) {
      const size_t l = static_cast<size_t>(rng.uniform() * t.letters.size());
      word.push_back(a.letter_index(t.letters[l]));
      const auto it = t.delta.find({want.back(), t.letters[l]});
      want.push_back(it == t.delta.end() ? want.back() : it->second);
    }
    ASSERT_EQ(ids(a, a.run(word)), want) << "word " << w;
  }
}

INSTANTIATE_TEST_SUITE_P(Assets, ShippedTable, ::testing::Values(kPaper, kExtended));

TEST(Automaton, ExtendedTableIsThePaperPlusItsThreeRecoveriesAndTheReplay) {
  // Written out from the comment at the top of extended.yaml: three transitions added, and
  // a failed shot goes back to finding the ball (q4 --w7--> q0) instead of ending (q5).
  const Automaton paper = Automaton::load(kPaper);
  const Automaton ext = Automaton::load(kExtended);
  EXPECT_EQ(ext.transition_count(), paper.transition_count() + 3);
  const std::vector<std::array<const char*, 3>> added = {
      {"q2", "w2", "q0"}, {"q2", "w1", "q1"}, {"q3", "w1", "q1"}, {"q4", "w7", "q0"}};
  for (int s = 0; s < 6; ++s)
    for (int l = 0; l < 7; ++l) {
      std::string want = paper.states()[paper.next(s, l)].id;
      for (const auto& t : added)
        if (paper.states()[s].id == t[0] && paper.letters()[l].id == t[1]) want = t[2];
      EXPECT_EQ(ext.states()[ext.next(s, l)].id, want) << s << " " << l;
    }
}

TEST(Automaton, InitialAndFinalStatesNeedNotBeFirstOrLast) {
  // The shipped tables start in their first state and end in their last; an engine that
  // assumed either would pass them.
  const Automaton a = Automaton::parse(
      "states: [{id: a}, {id: b}, {id: c}]\nletters: [{id: x}, {id: y}]\ninitial: b\n"
      "final: [a, b]\ntransitions:\n  - [b, x, c]\n  - [c, y, a]\n",
      "t.yaml");
  EXPECT_EQ(a.initial(), 1);
  EXPECT_EQ(ids(a, a.run({})), (std::vector<std::string>{"b"}));
  EXPECT_EQ(ids(a, a.run({1, 0, 1, 0})), (std::vector<std::string>{"b", "b", "c", "a", "a"}));
  EXPECT_TRUE(a.is_final(0));
  EXPECT_TRUE(a.is_final(1));
  EXPECT_FALSE(a.is_final(2));
  EXPECT_EQ(a.state_index("d"), -1);
  EXPECT_EQ(a.letter_index("q0"), -1);
}

std::string error_of(const std::string& yaml) {
  try {
    Automaton::parse(yaml, "t.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kHead =
    "states: [{id: a}, {id: b}]\nletters: [{id: x}, {id: y}]\ninitial: a\nfinal: [b]\n";

// A table must be able to end: a final state, at least one transition, and a final state
// reachable from the initial one (each message names the key's line).
TEST(Automaton, LoaderRejectsTablesThatCannotEnd) {
  EXPECT_EQ(
      error_of("states: [{id: a}, {id: b}]\nletters: [{id: x}]\ninitial: a\nfinal: []\n"
               "transitions: [[a, x, b]]\n"),
      "t.yaml:4: key 'final': no final state: an episode could never end in the table's sense");
  EXPECT_EQ(error_of(std::string(kHead) + "transitions: []\n"),
            "t.yaml:5: key 'transitions': no transitions: the robot would never leave a");
  // b is final but only reachable from c, which nothing reaches.
  EXPECT_EQ(error_of("states: [{id: a}, {id: b}, {id: c}]\nletters: [{id: x}]\ninitial: a\n"
                     "final: [b]\ntransitions: [[c, x, b], [b, x, a]]\n"),
            "t.yaml:4: key 'final': no final state is reachable from a");
  // Reachable through two steps: accepted.
  EXPECT_EQ(error_of("states: [{id: a}, {id: b}, {id: c}]\nletters: [{id: x}, {id: y}]\n"
                     "initial: a\nfinal: [c]\ntransitions: [[a, x, b], [b, y, c]]\n"),
            "");
}

TEST(Automaton, LoaderRejectsNonDeterminismAndUnknownNames) {
  EXPECT_EQ(error_of(std::string(kHead) + "transitions:\n  - [a, x, b]\n  - [a, x, a]\n"),
            "t.yaml:7: key 'transitions[1]': not deterministic: a second transition for (a, "
            "x) -> a, already -> b");
  EXPECT_EQ(error_of(std::string(kHead) + "transitions:\n  - [a, z, b]\n"),
            "t.yaml:6: key 'transitions[0][1]': unknown letter 'z'");
  EXPECT_EQ(error_of(std::string(kHead) + "transitions:\n  - [c, x, b]\n"),
            "t.yaml:6: key 'transitions[0][0]': unknown state 'c'");
  EXPECT_NE(error_of(std::string(kHead) + "transitions: []\nextra: 1\n").find("unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("states: [{id: a}]\nletters: [{id: x}]\ninitial: q\nfinal: [a]\n"
                     "transitions: []\n")
                .find("unknown state 'q'"),
            std::string::npos);
  EXPECT_NE(error_of("states: [{id: a}]\nletters: [{id: x}]\ninitial: a\nfinal: [z]\n"
                     "transitions: []\n")
                .find("unknown state 'z'"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kHead) + "transitions:\n  - [a, x]\n")
                .find("a transition is [state, letter, next state]"),
            std::string::npos);
  EXPECT_EQ(error_of(std::string(kHead) + "transitions:\n  - [a, x, q]\n"),
            "t.yaml:6: key 'transitions[0][2]': unknown state 'q'");
}

TEST(Automaton, LoaderRejectsDuplicateIds) {
  // The first entry duplicated too (an index test written "> 0" would miss it).
  for (const char* states : {"[{id: a}, {id: a}]", "[{id: a}, {id: b}, {id: b}]"})
    EXPECT_NE(error_of(std::string("states: ") + states +
                       "\nletters: [{id: x}]\ninitial: a\nfinal: []\ntransitions: []\n")
                  .find("duplicate id"),
              std::string::npos)
        << states;
  EXPECT_NE(error_of("states: [{id: a}]\nletters: [{id: x}, {id: x}]\ninitial: a\nfinal: []\n"
                     "transitions: []\n")
                .find("duplicate id 'x'"),
            std::string::npos);
}

}  // namespace
}  // namespace spotkick::behavior
