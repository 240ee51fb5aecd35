// Scenario text -> sim::parse_scenario. Asset paths resolve against a folder that does not
// exist, so only the scenario file itself is parsed.
#include "common/error.hpp"
#include "fuzz/fuzz_common.hpp"
#include "sim/episode/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    spotkick::sim::parse_scenario(spotkick::fuzz::as_text(data, size), "fuzz_scenario.yaml",
                                  "/nonexistent");
  } catch (const spotkick::InputError&) {
  }
  return 0;
}
