// Runs the spotkick program and captures its exit status, stdout and stderr.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace spotkick::testing {

struct CliResult {
  int status = -1;       ///< exit status, or -1 when killed by a signal
  bool signalled = false;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `spotkick ARGS` (ARGS is passed to sh as written).
inline CliResult run_cli(const std::string& args) {
  static int counter = 0;
  const std::string base = ::testing::TempDir() + "/spotkick_cli_" + std::to_string(::getpid()) +
                           "_" + std::to_string(counter++);
  const std::string cmd = std::string(SPOTKICK_BIN) + " " + args + " >" + base + ".out 2>" +
                          base + ".err";
  const int raw = std::system(cmd.c_str());
  CliResult r;
  if (WIFEXITED(raw)) r.status = WEXITSTATUS(raw);
  r.signalled = WIFSIGNALED(raw) || (WIFEXITED(raw) && WEXITSTATUS(raw) > 128);
  r.out = slurp(base + ".out");
  r.err = slurp(base + ".err");
  return r;
}

inline std::string asset(const std::string& rel) {
  return std::string(SPOTKICK_SOURCE_DIR) + "/assets/" + rel;
}

}  // namespace spotkick::testing
