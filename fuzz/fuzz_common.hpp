// Shared by the libFuzzer targets: a target passes when the only exception that leaves a
// loader is spotkick::InputError (docs/design.md, Errors). Anything else escapes
// LLVMFuzzerTestOneInput, reaches std::terminate and is reported by libFuzzer as a crash;
// broken invariants call trap() so they are crashes too.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include "tests/support/source_paths.hpp"

namespace spotkick::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

[[noreturn]] inline void trap(const char* what) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  __builtin_trap();
}

/// assets/ of the source tree (seed corpora, the robot model the motion fuzzer checks against).
inline std::string asset(const std::string& rel) {
  return std::string(SPOTKICK_SOURCE_DIR) + "/assets/" + rel;
}

}  // namespace spotkick::fuzz
