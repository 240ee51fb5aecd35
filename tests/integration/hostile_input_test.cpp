// Hostile command lines and environments (the new-user audit): each must exit 2 with a
// message naming the flag or variable and the bad value, never run with a silent default.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "tests/integration/cli_runner.hpp"

namespace spotkick::testing {
namespace {

std::string quick_scenario() {
  const std::string path = ::testing::TempDir() + "/hostile_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << "name: hostile\nperception: {source: oracle}\nkeeper: {script: none}\n";
  return path;
}

std::string out_dir(const std::string& name) {
  return ::testing::TempDir() + "/hostile_out_" + std::to_string(::getpid()) + "_" + name;
}

void expect_refused(const CliResult& r, const std::string& fragment) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(r.signalled);
  EXPECT_NE(r.err.find(fragment), std::string::npos) << "stderr: " << r.err;
}

TEST(HostileSeeds, OutOfRangeOrNotDecimalIsRefused) {
  const std::string s = quick_scenario();
  for (const char* seed : {"-1", "18446744073709551616", "''", "1e3", "0x10", "+5"})
    for (const char* cmd : {"run", "render"})
      expect_refused(run_cli(std::string(cmd) + " " + s + " --seed " + seed),
                     "a seed is a whole number 0 .. 18446744073709551615");
  expect_refused(run_cli("batch " + s + " --episodes 1 --seed -1 --out " + out_dir("seed")),
                 "--seed '-1'");
  // The largest seed is a seed.
  EXPECT_EQ(run_cli("run " + s + " --seed 18446744073709551615 --json").status, 0);
}

TEST(HostileShards, EnvironmentAndFlagsAreValidated) {
  const std::string b = "batch " + quick_scenario() + " --episodes 2 --out " + out_dir("shards");
  expect_refused(run_cli(b + " --shards 3"), "--shards 3 needs JOB_COMPLETION_INDEX");
  expect_refused(run_cli(b + " --shards 0"), "--shards 0: need at least 1");
  expect_refused(run_cli_env("JOB_COMPLETION_INDEX=1", b), "give --shards N");
  expect_refused(run_cli_env("JOB_COMPLETION_INDEX=5", b + " --shards 2"), "not below --shards 2");
  expect_refused(run_cli_env("SLURM_ARRAY_TASK_ID=x SLURM_ARRAY_TASK_COUNT=2", b),
                 "SLURM_ARRAY_TASK_ID='x': expected a whole number");
  expect_refused(run_cli_env("SLURM_ARRAY_TASK_ID=1", b), "without SLURM_ARRAY_TASK_COUNT");
  // --array=1-10: ids 1..10 are shards 0..9; id 0 is no task of it.
  expect_refused(run_cli_env("SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_COUNT=10 SLURM_ARRAY_TASK_MIN=1", b),
                 "is not one of the 10 tasks");
  const CliResult last = run_cli_env(
      "SLURM_ARRAY_TASK_ID=10 SLURM_ARRAY_TASK_COUNT=10 SLURM_ARRAY_TASK_MIN=1", b);
  EXPECT_EQ(last.status, 0) << last.err;
  EXPECT_NE(last.err.find("(shard 9/10)"), std::string::npos) << last.err;
}

}  // namespace
}  // namespace spotkick::testing
