#include "job_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace drumseg::app {

namespace {

pid_t start(const Job& job) {
  const int fd = ::open(job.log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + job.log + ": " + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fd, STDERR_FILENO);
  std::vector<char*> argv;
  for (const auto& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fd);
  if (rc != 0) throw std::runtime_error("cannot start " + job.argv[0] + " for " + job.name + ": " + std::strerror(rc));
  return pid;
}

int exit_status(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace

std::string last_percent(const std::string& log) {
  std::ifstream f(log, std::ios::binary);
  if (!f) return "";
  f.seekg(0, std::ios::end);
  const std::streamoff size = f.tellg();
  const std::streamoff from = size > 4096 ? size - 4096 : 0;
  f.seekg(from);
  std::string tail(static_cast<size_t>(size - from), '\0');
  f.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  static const std::regex percent(R"(([0-9]+(\.[0-9]+)?)%)");
  std::string last;
  for (auto it = std::sregex_iterator(tail.begin(), tail.end(), percent); it != std::sregex_iterator(); ++it)
    last = (*it)[1].str();
  return last.empty() ? "" : last + "%";
}

std::vector<int> run_jobs(const std::vector<Job>& jobs, const JobRunOptions& o) {
  enum class State { queued, running, done };
  std::vector<State> state(jobs.size(), State::queued);
  std::vector<pid_t> pid(jobs.size(), 0);
  std::vector<int> status(jobs.size(), -1);
  const int parallel = o.parallel < 1 ? 1 : o.parallel;
  bool stopping = false;
  auto report = [&] {
    if (!o.progress) return;
    std::string line;
    for (size_t k = 0; k < jobs.size(); ++k) {
      std::string s = state[k] == State::queued ? (stopping ? "not started" : "queued")
                      : state[k] == State::done ? (status[k] == 0 ? "done" : "exit " + std::to_string(status[k]))
                                                : last_percent(jobs[k].log);
      if (s.empty()) s = "starting";
      line += (line.empty() ? "" : " · ") + jobs[k].name + " " + s;
    }
    o.progress(line);
  };
  using Clock = std::chrono::steady_clock;
  auto last_report = Clock::now();
  size_t next = 0;
  int running = 0;
  for (;;) {
    bool changed = false;
    if (o.stop && *o.stop && !stopping) {
      stopping = true;
      for (size_t k = 0; k < jobs.size(); ++k)
        if (state[k] == State::running) ::kill(pid[k], SIGTERM);
    }
    while (!stopping && running < parallel && next < jobs.size()) {
      pid[next] = start(jobs[next]);
      state[next++] = State::running;
      ++running;
      changed = true;
    }
    for (size_t k = 0; k < jobs.size(); ++k) {
      if (state[k] != State::running) continue;
      int st = 0;
      const pid_t r = ::waitpid(pid[k], &st, WNOHANG);
      if (r == pid[k]) {
        status[k] = exit_status(st);
        state[k] = State::done;
        --running;
        changed = true;
      }
    }
    const bool finished = running == 0 && (stopping || next == jobs.size());
    if (changed || finished || Clock::now() - last_report >= std::chrono::duration<double>(o.progress_seconds)) {
      report();
      last_report = Clock::now();
    }
    if (finished) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

}  // namespace drumseg::app
