// Runs the spotkick program and captures its exit status, stdout and stderr.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include "tests/support/source_paths.hpp"

namespace spotkick::testing {

struct CliResult {
  int status = -1;  ///< exit status, or -1 when killed by a signal
  bool signalled = false;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `ENV spotkick ARGS` (passed to sh as written; ENV like "A=1 B=2" or empty).
inline CliResult run_cli_env(const std::string& env, const std::string& args) {
  static int counter = 0;
  const std::string base = ::testing::TempDir() + "/spotkick_cli_" + std::to_string(::getpid()) +
                           "_" + std::to_string(counter++);
  const std::string cmd =
      env + " " + std::string(SPOTKICK_BIN) + " " + args + " >" + base + ".out 2>" + base + ".err";
  const int raw = std::system(cmd.c_str());
  CliResult r;
  if (WIFEXITED(raw)) r.status = WEXITSTATUS(raw);
  r.signalled = WIFSIGNALED(raw) || (WIFEXITED(raw) && WEXITSTATUS(raw) > 128);
  r.out = slurp(base + ".out");
  r.err = slurp(base + ".err");
  return r;
}

/// Runs `spotkick ARGS`.
inline CliResult run_cli(const std::string& args) { return run_cli_env("", args); }

inline std::string asset(const std::string& rel) {
  return std::string(SPOTKICK_SOURCE_DIR) + "/assets/" + rel;
}

}  // namespace spotkick::testing
