#include "common/outcome.hpp"

namespace spotkick {

std::string to_string(Outcome o) {
  switch (o) {
    case Outcome::goal:
      return "goal";
    case Outcome::save:
      return "save";
    case Outcome::miss:
      return "miss";
    case Outcome::out:
      return "out";
    case Outcome::timeout:
      return "timeout";
    case Outcome::error:
      return "error";
    case Outcome::stopped:
      return "stopped";
  }
  return "?";
}

namespace {
// Every outcome in report order; `stopped` last (it never appears in results files).
constexpr Outcome kAll[] = {Outcome::goal,    Outcome::save,  Outcome::miss,   Outcome::out,
                            Outcome::timeout, Outcome::error, Outcome::stopped};
}  // namespace

std::optional<Outcome> outcome_from_string(const std::string& name) {
  for (Outcome o : kAll)
    if (to_string(o) == name) return o;
  return std::nullopt;
}

const std::vector<std::string>& outcome_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (Outcome o : kAll)
      if (o != Outcome::stopped) n.push_back(to_string(o));
    return n;
  }();
  return names;
}

}  // namespace spotkick
