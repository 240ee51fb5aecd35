// Colour file text -> vision::parse_color_spec; an accepted spec must also build its
// ColorTable, and the table must agree with the brute-force classifier on a few pixels.
#include "common/error.hpp"
#include "fuzz/fuzz_common.hpp"
#include "vision/color_spec.hpp"
#include "vision/color_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace spotkick::vision;
  ColorSpec spec;
  try {
    spec = parse_color_spec(spotkick::fuzz::as_text(data, size), "fuzz_colors.yaml");
  } catch (const spotkick::InputError&) {
    return 0;
  }
  try {
    const ColorTable table(spec);
    // Pixels taken from the input itself, so the fuzzer can steer them.
    for (std::size_t i = 0; i + 2 < size && i < 3 * 64; i += 3) {
      const std::uint8_t r = data[i], g = data[i + 1], b = data[i + 2];
      if (table.classify(r, g, b) != classify_brute_force(spec, r, g, b))
        spotkick::fuzz::trap("ColorTable::classify != classify_brute_force");
    }
  } catch (const spotkick::InputError&) {
  }
  return 0;
}
