// A batch worker in its own process: a copy of the program, started with a command that
// ends in sim::serve_batch_worker, fed one task per line on its stdin and answering one
// result line per task on its stdout.
//
// Why processes: every EGL context of a process shares one llvmpipe screen, and llvmpipe
// rasterises a frame under that screen's lock, so worker threads queue for it; worker
// processes each have their own (measured here: 2 jobs on 2 cores 1.6x the episodes per
// second of one as threads, 1.77x as processes).
//
// Protocol (text lines): the worker first says "ready" or "error MESSAGE"; then for each
// task line "SCENARIO_INDEX EPISODE_INDEX" it answers the episode's JSON line. EOF on its
// stdin ends it.
#pragma once

#include <sys/types.h>

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace spotkick::sim {

class WorkerProcess {
 public:
  /// Starts COMMAND (argv[0] is the program's path) with "--worker-id ID" inserted after
  /// its first two words (the program and its subcommand). Blocks SIGPIPE on the calling
  /// thread, which must be the one that calls run().
  /// Throws RenderError when it cannot be started.
  WorkerProcess(const std::vector<std::string>& command, int id);
  /// Closes the worker's stdin and waits for it.
  ~WorkerProcess();
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;

  /// Empty when the worker said "ready", else why it cannot work.
  std::string handshake();
  /// The result line of task (SCENARIO, INDEX), without the newline; nullopt when the
  /// worker ended instead of answering (it said why on its stderr).
  std::optional<std::string> run(size_t scenario, long long index);
  /// Same for any one-line task (a tournament's "MODEL SEED").
  std::optional<std::string> run_task(const std::string& line);

 private:
  std::optional<std::string> read_line();
  pid_t pid_ = -1;
  int to_worker_ = -1;
  std::FILE* from_worker_ = nullptr;
};

}  // namespace spotkick::sim
