// Checks made before an input file is read: it exists, it is a regular file (a folder,
// /dev/zero or a FIFO would be read forever or not at all), and it is not larger than the
// limit for its kind.
#pragma once

#include <string>

namespace spotkick {

/// Largest configuration file read (YAML, URDF, camera JSON): far above any real one (the
/// largest shipped file is a few tens of KiB), far below what would exhaust memory.
constexpr long long kMaxConfigBytes = 8LL << 20;

/// Throws InputError naming PATH when it is missing, not a regular file, or larger than
/// MAX_BYTES (< 0: no limit).
void check_input_file(const std::string& path, long long max_bytes = kMaxConfigBytes);

/// PATH's file name without its folder and its last extension ("a/b.yaml" -> "b"): the
/// default name of a scenario, profile or motion file.
std::string file_stem(const std::string& path);

}  // namespace spotkick
