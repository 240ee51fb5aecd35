// Error tiers (docs/design.md, Errors):
//  - InputError: bad input at a file or API boundary. Names file, line, key and the bad
//    value; the CLI turns it into exit status 2.
//  - SPOTKICK_ASSERT: invariants, armed unless NDEBUG.
//  - Numerical trouble inside a step is not an exception: it is counted in the episode state.
#pragma once

#include <cassert>
#include <stdexcept>
#include <string>

namespace spotkick {

/// Bad user input. what() is the full, human-readable message.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// Builds "FILE:LINE: key 'KEY': MESSAGE" (line is 1-based; 0 means unknown).
std::string format_location(const std::string& file, int line, const std::string& key,
                            const std::string& message);

/// Throws InputError with format_location's message.
[[noreturn]] void throw_input_error(const std::string& file, int line, const std::string& key,
                                    const std::string& message);

}  // namespace spotkick

#define SPOTKICK_ASSERT(cond) assert(cond)
