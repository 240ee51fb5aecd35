// Hostile command lines and environments (the new-user audit): each must exit 2 with a
// message naming the flag or variable and the bad value, never run with a silent default.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <thread>

#include "tests/integration/cli_runner.hpp"

namespace spotkick::testing {
namespace {

std::string quick_scenario() {
  const std::string path =
      ::testing::TempDir() + "/hostile_" + std::to_string(::getpid()) + ".yaml";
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
  expect_refused(
      run_cli_env("SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_COUNT=10 SLURM_ARRAY_TASK_MIN=1", b),
      "is not one of the 10 tasks");
  const CliResult last =
      run_cli_env("SLURM_ARRAY_TASK_ID=10 SLURM_ARRAY_TASK_COUNT=10 SLURM_ARRAY_TASK_MIN=1", b);
  EXPECT_EQ(last.status, 0) << last.err;
  EXPECT_NE(last.err.find("(shard 9/10)"), std::string::npos) << last.err;
}

TEST(HostileWorkers, AWorkerWithoutAContextIsNamedAndTheSummaryStillWritten) {
  const std::string s = quick_scenario();
  // Two workers, the second cannot render: the first runs every episode.
  const std::string a = out_dir("worker_a");
  const CliResult one = run_cli_env("SPOTKICK_FAULT_EGL_WORKER=1",
                                    "batch " + s + " --episodes 2 --jobs 2 --out " + a);
  EXPECT_EQ(one.status, 0) << one.err;
  EXPECT_NE(one.err.find("batch: worker 1 could not create its EGL context"), std::string::npos)
      << one.err;
  EXPECT_NE(slurp(a + "/summary.json").find("\"episodes\": 2"), std::string::npos);
  // The only worker cannot render: exit 2 naming it, and a summary of what ran (nothing).
  const std::string b = out_dir("worker_b");
  expect_refused(run_cli_env("SPOTKICK_FAULT_EGL_WORKER=0",
                             "batch " + s + " --episodes 2 --jobs 1 --out " + b),
                 "worker 0 could not create its EGL context");
  EXPECT_FALSE(slurp(b + "/summary.json").empty());
  // Rerun without the fault: it finishes.
  EXPECT_EQ(run_cli("batch " + s + " --episodes 2 --jobs 1 --out " + b).status, 0);
}

TEST(HostileWorkers, AWorkerProcessThatDiesIsNamedAndARerunFinishes) {
  const std::string s = quick_scenario();
  const std::string dir = out_dir("worker_dies");
  // Worker 1 dies on its first episode; worker 0 runs the others; that one is missing.
  // Twelve episodes, so a worker 1 slow to start (a loaded machine) still gets one before
  // worker 0 has taken them all.
  const CliResult r = run_cli_env("SPOTKICK_FAULT_WORKER_EXIT=1",
                                  "batch " + s + " --episodes 12 --jobs 2 --out " + dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("worker 1 ended during episode"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("11 of 12 episodes ran (summary written)"), std::string::npos) << r.err;
  EXPECT_NE(slurp(dir + "/summary.json").find("\"episodes\": 11"), std::string::npos);
  const CliResult again = run_cli("batch " + s + " --episodes 12 --jobs 2 --out " + dir);
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("ran 1, skipped 11"), std::string::npos) << again.err;
}

TEST(HostileAssets, DefaultsResolveFromAnyDirectoryAndABadOverrideIsNamed) {
  const CliResult r = run_cli_env("cd / &&", "gaitgen --check");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE((r.out + r.err).find("are up to date"), std::string::npos) << r.out << r.err;
  expect_refused(run_cli_env("SPOTKICK_ASSETS=/nonexistent", "gaitgen --check"),
                 "SPOTKICK_ASSETS='/nonexistent': not an asset folder");
}

TEST(NewUser, HelpShowsEveryDefaultAndRecordNamesWhatItWrites) {
  const CliResult batch = run_cli("batch --help");
  EXPECT_EQ(batch.status, 0);
  const std::string jobs =
      "--jobs INT=" + std::to_string(std::max(1u, std::thread::hardware_concurrency()));
  for (const std::string& d :
       {std::string("--episodes INT=100"), jobs, std::string("--seed TEXT=1"),
        std::string("--out TEXT=results"), std::string("--behavior")})
    EXPECT_NE(batch.out.find(d), std::string::npos) << d << "\n" << batch.out;
  const CliResult run = run_cli("run --help");
  for (const char* d :
       {"camera.mp4", "overview.mp4", "trace.jsonl", "camera_kick.png", "overview_kick.png"})
    EXPECT_NE(run.out.find(d), std::string::npos) << d;
}

TEST(NewUser, RecordedVideosAreH264WhereTheEncoderExists) {
  const std::string dir = out_dir("record");
  const CliResult r = run_cli("run " + quick_scenario() + " --record " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string video = slurp(dir + "/camera.mp4");
  // An H.264 track carries an avcC box; without the encoder the fallback is said on stderr.
  const bool h264 = video.find("avcC") != std::string::npos;
  EXPECT_TRUE(h264 || r.err.find("no H.264 encoder") != std::string::npos) << r.err;
  EXPECT_GT(slurp(dir + "/overview.mp4").size(), 1000u);
  EXPECT_FALSE(slurp(dir + "/trace.jsonl").empty());
}

TEST(HostileStats, AbsentScenariosAreNotCheckedAndShownOnce) {
  const std::string d = out_dir("absent");
  ASSERT_EQ(run_cli("batch " + quick_scenario() + " --episodes 1 --out " + d).status, 0);
  const std::string expect = d + "/expect.yaml";
  std::ofstream(expect)
      << "scenarios:\n  hostile: {goal_rate: {min: 0.1}}\n  elsewhere: {goal_rate: {min: 0.9}}\n";
  const CliResult r = run_cli("stats " + d + "/episodes.jsonl --expect " + expect);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("not checked (no episodes in these results): elsewhere"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace spotkick::testing
