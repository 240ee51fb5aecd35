#include "sim/batch/worker_process.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "sim/render/render_egl.hpp"

extern char** environ;

namespace spotkick::sim {

WorkerProcess::WorkerProcess(const std::vector<std::string>& command, int id) {
  // A worker that dies must not take this process with it: SIGPIPE is blocked on this
  // thread, the one that feeds the worker (the signal is raised on the writing thread), so
  // a write to a dead worker fails with EPIPE instead.
  sigset_t pipe_signal;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, nullptr);
  std::vector<std::string> args = command;
  const size_t at = std::min<size_t>(2, args.size());  // after the program and its subcommand
  args.insert(args.begin() + static_cast<std::ptrdiff_t>(at), {"--worker-id", std::to_string(id)});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // Close-on-exec everywhere: a sibling worker must not hold this worker's stdin open.
  int in[2], out[2];
  if (::pipe2(in, O_CLOEXEC) != 0) throw RenderError(std::string("pipe: ") + std::strerror(errno));
  if (::pipe2(out, O_CLOEXEC) != 0) {
    const int err = errno;
    ::close(in[0]), ::close(in[1]);
    throw RenderError(std::string("pipe: ") + std::strerror(err));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  const int rc = ::posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(in[0]);
  ::close(out[1]);
  if (rc != 0) {
    ::close(in[1]), ::close(out[0]);
    throw RenderError("cannot start worker process " + args[0] + ": " + std::strerror(rc));
  }
  to_worker_ = in[1];
  from_worker_ = ::fdopen(out[0], "r");
}

WorkerProcess::~WorkerProcess() {
  if (to_worker_ >= 0) ::close(to_worker_);  // EOF: the worker returns
  if (from_worker_) std::fclose(from_worker_);
  if (pid_ > 0) {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
}

std::optional<std::string> WorkerProcess::read_line() {
  if (!from_worker_) return std::nullopt;
  std::string line;
  for (int c = std::fgetc(from_worker_); c != EOF; c = std::fgetc(from_worker_)) {
    if (c == '\n') return line;
    line.push_back(static_cast<char>(c));
  }
  return std::nullopt;  // ended (a torn line is no answer)
}

std::string WorkerProcess::handshake() {
  const std::optional<std::string> first = read_line();
  if (!first) return "the worker process ended before it was ready";
  if (*first == "ready") return "";
  if (first->rfind("error ", 0) == 0) return first->substr(6);
  return "unexpected first line from the worker process: " + *first;
}

std::optional<std::string> WorkerProcess::run(size_t scenario, long long index) {
  return run_task(std::to_string(scenario) + " " + std::to_string(index));
}

std::optional<std::string> WorkerProcess::run_task(const std::string& line) {
  const std::string task = line + "\n";
  if (::write(to_worker_, task.data(), task.size()) != static_cast<ssize_t>(task.size()))
    return std::nullopt;
  return read_line();
}

}  // namespace spotkick::sim
