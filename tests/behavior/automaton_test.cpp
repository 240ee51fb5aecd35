#include "behavior/automaton.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"

namespace spotkick::behavior {
namespace {

const std::string kPaper = std::string(SPOTKICK_SOURCE_DIR) + "/assets/behavior/paper.yaml";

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
  EXPECT_NE(error_of("states: [{id: a}]\nletters: [{id: x}]\ninitial: q\nfinal: []\n"
                     "transitions: []\n").find("unknown state 'q'"), std::string::npos);
}

}  // namespace
}  // namespace spotkick::behavior
