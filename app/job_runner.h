// Independent runs side by side: each job is a child process (here: drumseg
// itself) with its stdout and stderr in a log file, at most `parallel` at a
// time, in the given order. One progress line for all of them: the newest
// "NN.N%" each log shows.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace drumseg::app {

struct Job {
  std::string name;               // shown in the progress line
  std::vector<std::string> argv;  // argv[0]: the program's path
  std::string log;                // stdout + stderr, appended
};

struct JobRunOptions {
  int parallel = 1;
  // Called with a line such as "A 41% · B 12% · C queued · D done" every
  // `progress_seconds` and when a job starts or ends; null: no progress.
  std::function<void(const std::string&)> progress;
  double progress_seconds = 10.0;
  // When it becomes true the running jobs get SIGTERM (drumseg checkpoints
  // and stops) and no further job starts.
  const std::atomic<bool>* stop = nullptr;
};

// Runs the jobs; returns each one's exit status (128 + signal when killed by
// one; -1 when it was never started because of a stop). Throws
// std::runtime_error when a child cannot be started.
std::vector<int> run_jobs(const std::vector<Job>& jobs, const JobRunOptions& options);

// The newest "NN.N%" in the last 4 kB of `log`, or "" when none.
std::string last_percent(const std::string& log);

}  // namespace drumseg::app
