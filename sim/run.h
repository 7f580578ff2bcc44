// run_case: one whole drum run as `drumseg simulate` does it — pour and
// settle (to the grain counts, or to case.target_Phi), vibrate for
// run.duration, write the trajectory, the in-situ averages and checkpoints,
// or continue an interrupted file (resume). Shared by simulate, reproduce
// and sweep.
#pragma once

#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>

#include "config.h"
#include "simulation.h"

namespace drumseg::sim {

struct RunOptions {
  std::string out;       // HDF5 trajectory; the XDMF sidecar goes beside it
  int threads = 1;
  bool resume = false;   // continue `out` from its last checkpoint
  bool force = false;    // overwrite `out`
  // Start from the newest checkpoint of this drumseg file instead of pouring
  // (state.h: the config must fit its grains and drum). The run goes on from
  // the state's time for run.duration more seconds (stored: the end time).
  std::string from_state;
  // Phi of a settled bed, needed with case.target_Phi (analysis::measured_filling).
  std::function<double(const Simulation&)> measure_Phi;
  std::function<void(const std::string&)> note;                      // a line of news
  std::function<void(long step, long total, double time, int grains)> progress;  // every <= 100 steps
  const std::atomic<bool>* stop = nullptr;  // set: checkpoint and return early (during the fill: Interrupted)
};

// Thrown by run_case when options.stop is set while the drum is being filled
// (before the trajectory exists: nothing is written, nothing to resume).
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RunResult {
  bool completed;            // false: stopped early (resumable)
  long frames;
  double time;               // simulated time reached [s]
  double wall_seconds;       // of this segment's vibration loop (the file keeps all segments')
  double particle_steps_per_second;
  long steps;                // vibrated steps of this segment (0: a resumed run already at its duration)
  // Why a run stopped early other than by a stop request (empty then): the
  // disk nearly full, its file checkpointed and resumable.
  std::string stop_reason = {};
};

// The free bytes a run keeps on its disk: below them it checkpoints and
// stops rather than fail a write (HDF5 cannot recover a file from that).
// 64 MiB and 4 kB per grain; DRUMSEG_DISK_RESERVE_BYTES overrides it.
double disk_reserve_bytes(long grains);

// Throws std::invalid_argument for a bad config, a state that does not fit
// it or an existing output without force/resume, std::runtime_error for I/O
// failures.
RunResult run_case(SimConfig config, const RunOptions& options);

// The .xdmf path beside an .h5 path.
std::string xdmf_path_for(const std::string& h5_path);

// The config of the run in `path`, to resume it (read_config); a file that
// holds no complete checkpoint (killed before its first one was written) is
// an error saying the run must start again.
SimConfig config_to_resume(const std::string& path);

}  // namespace drumseg::sim
