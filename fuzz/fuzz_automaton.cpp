// Automaton table text -> behavior::Automaton::parse; an accepted automaton reads a word made
// of the input bytes (every state on the path must be a valid index).
#include <vector>

#include "behavior/automaton.hpp"
#include "common/error.hpp"
#include "fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using spotkick::behavior::Automaton;
  try {
    const Automaton a = Automaton::parse(spotkick::fuzz::as_text(data, size), "fuzz_fsm.yaml");
    const int n_states = static_cast<int>(a.states().size());
    const int n_letters = static_cast<int>(a.letters().size());
    if (n_states < 1 || n_letters < 1) spotkick::fuzz::trap("automaton without states or letters");
    std::vector<int> word;
    for (std::size_t i = 0; i < size && i < 256; ++i) word.push_back(data[i] % n_letters);
    for (const int s : a.run(word)) {
      if (s < 0 || s >= n_states) spotkick::fuzz::trap("state index out of range");
      (void)a.is_final(s);
    }
  } catch (const spotkick::InputError&) {
  }
  return 0;
}
