// What a kicker or keeper policy throws when it cannot decide (a Python policy's exception,
// an action it cannot carry out): the episode ends with outcome `error` naming it, at the
// time it happened, instead of the exception leaving Episode::step(). Any other exception
// from a policy still leaves step() (batch records it as that episode's error).
#pragma once

#include <stdexcept>
#include <string>

namespace spotkick::sim {

class PolicyError : public std::runtime_error {
 public:
  explicit PolicyError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace spotkick::sim
