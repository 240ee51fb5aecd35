#include "app/cli_values.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>

#include "common/error.hpp"

namespace spotkick::app {

std::uint64_t parse_seed(const std::string& flag, const std::string& text) {
  const auto bad = [&]() {
    throw InputError(flag + " '" + text +
                     "': a seed is a whole number 0 .. 18446744073709551615, written in decimal");
  };
  if (text.empty() || text.size() > 20) bad();
  for (char c : text)
    if (c < '0' || c > '9') bad();
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) bad();
  return v;
}

std::pair<int, int> parse_shard(const std::string& text) {
  int k = -1, n = -1;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &k, &slash, &n, &extra) != 3 || slash != '/')
    throw InputError("--shard: expected K/N (e.g. 0/4), got '" + text + "'");
  return {k, n};
}

}  // namespace spotkick::app
