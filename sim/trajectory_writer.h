// TrajectoryWriter: writes a run to HDF5 in the layout of
// trajectory_layout.h (H5MD), flushing after every frame so that a killed
// run leaves a readable file with every frame written so far, and keeps two
// alternating checkpoint slots (checkpoint.h) from which --resume continues
// the run bitwise identically, and the results of the in-situ averages where
// the readers look for them. write_xdmf() writes the sidecar of xdmf.h.
// Reading a file's parameters: trajectory_reader.h.
#pragma once

#include <H5Cpp.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "averages.h"
#include "config.h"
#include "simulation.h"

namespace drumseg::sim {

// An output that exists, asked neither to be overwritten nor continued
// (RunOptions::force / resume). The command line names its own flags.
struct OutputExists : std::invalid_argument {
  explicit OutputExists(const std::string& output)
      : std::invalid_argument("output " + output + " exists (neither overwritten nor continued)"), path(output) {}
  std::string path;
};

class TrajectoryWriter {
 public:
  // Creates `path` (overwriting it only when `overwrite`; otherwise an
  // existing file throws) with the grains' static data and the config, plus
  // `extra` attributes of /parameters (e.g. the fill report).
  TrajectoryWriter(const std::string& path, const SimConfig& config, const std::vector<int>& species,
                   const std::vector<double>& radius, const std::vector<double>& mass, bool overwrite,
                   const std::map<std::string, std::string>& extra = {});
  TrajectoryWriter(const std::string& path, const Simulation& sim, bool overwrite,
                   const std::map<std::string, std::string>& extra = {})
      : TrajectoryWriter(path, sim.config(), sim.species(), sim.radius(), sim.mass(), overwrite, extra) {}

  // Continues a file written by an interrupted run: restores its newest
  // valid checkpoint into `sim` (built from the file's config) and replaces
  // the file by a fresh one with its parameters (`changed` applied), the
  // frames and wall records up to that checkpoint and the checkpoint, so
  // that nothing a kill may have left half-written is carried on.
  static TrajectoryWriter resume(const std::string& path, Simulation& sim, Averages& averages,
                                 const std::map<std::string, std::string>& changed = {});

  // One frame: drum-frame positions, velocities and angular velocities.
  struct Frame {
    long step;
    double time, drum_position, phase;
    const std::vector<Vec3>& x;
    const std::vector<Vec3>& v;
    const std::vector<Vec3>& w;
  };
  void append_frame(const Frame& f);
  void append_frame(const Simulation& sim) {
    append_frame({sim.step_count(), sim.time(), sim.drum_position(), sim.phase(), sim.positions(),
                  sim.velocities(), sim.angular_velocities()});
  }
  void append_wall_contacts(double time, double phase, const std::vector<WallContact>& contacts);
  void append_wall_contacts(const Simulation& sim) { append_wall_contacts(sim.time(), sim.phase(), sim.wall_contacts()); }
  // Writes the averages' results (/observables/flow_rate, wall_force_map)
  // and a checkpoint of the simulation and the averages.
  void write_checkpoint(const Simulation& sim, const Averages& averages);
  // A parameter: in /parameters now and in every later checkpoint.
  void set_attribute(const std::string& key, const std::string& value);
  // A parameter that changes as the run goes (the loop's totals): in the
  // next checkpoints only (/parameters is not rewritten during a run).
  void set_checkpointed_parameter(const std::string& key, const std::string& value);
  void mark_complete();

  long frames() const { return static_cast<long>(frame_times_.size()); }
  const std::string& path() const { return path_; }
  void write_xdmf(const std::string& xdmf_path) const;

 private:
  void flush();
  // For a run resumed from a file without frame digests.
  void drop_frame_digests();
  // For a run resumed from a file without spin and wall-contact digests.
  void drop_series_digests();

  std::string path_;
  H5::H5File file_;
  int n_;
  long wall_rows_ = 0;
  long checkpoint_seq_ = 0;
  bool frame_digests_ = true;
  bool series_digests_ = true;
  std::vector<double> frame_times_;
  std::map<std::string, std::string> parameters_;  // what /parameters holds, plus the checkpointed ones
};

// A state file: the grains, the config, `extra` parameters and one
// checkpoint of `sim`, no frames (what `simulate --from-state` starts from).
void write_state_file(const std::string& path, const Simulation& sim, bool overwrite,
                      const std::map<std::string, std::string>& extra = {});

}  // namespace drumseg::sim
