// Strict parsing of command-line values that CLI11 would wrap or default silently.
#pragma once

#include <cstdint>
#include <string>
#include <utility>

namespace spotkick::app {

/// A seed: decimal digits only, 0 .. 2^64 - 1 ("-1", "", "1e3" and 2^64 are InputErrors
/// naming FLAG and the text).
std::uint64_t parse_seed(const std::string& flag, const std::string& text);

/// "K/N" of --shard (the range is checked by the command).
std::pair<int, int> parse_shard(const std::string& text);

}  // namespace spotkick::app
