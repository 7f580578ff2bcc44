// The in-situ averages a drumseg run stores (sim/observables.h, names from
// sim/trajectory_layout.h), read as they are stored: the two Eulerian flow
// rates /observables/flow_rate_eulerian_{lab,drum} (mean Q_z,j over the
// run's averaging window and the means per block of block_time seconds),
// /observables/wall_force_map (sums of F_n, F_tau and counts per
// [theta][phase] bin) and /observables/wall_drive (per-block drive sums).
// They cover the run's own window (attributes first_time .. last_time).
// The estimates made from them are analysis/in_situ.h's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/observables.h"

namespace drumseg::io {

// The frame of an in-situ flow rate's boxes and velocities.
enum class InSituFrame { lab, drum };

// What one in-situ flow-rate group stores.
struct InSituFlowRecord {
  std::vector<double> mean;  // [bins], over the run's whole averaging window
  long samples = 0;
  double first_time = 0.0, last_time = 0.0, block_time = 0.0;
  std::vector<std::vector<double>> blocks;  // [blocks][bins] means per block
};

// The group of one frame. Nothing when the file has none or it holds no sample.
std::optional<InSituFlowRecord> read_in_situ_flow_record(const std::string& path, InSituFrame frame);

// True when the file holds format 1's single in-situ flow rate (drum-fixed
// boxes summing lab v_z: frames mixed box by box), which readers ignore.
bool has_legacy_in_situ_flow_rate(const std::string& path);

// What /observables/wall_force_map stores: sums per [theta][phase] bin
// (row-major), and the span of the flow rates it was sampled with.
struct InSituWallMapRecord {
  int theta_bins = 0, phase_bins = 0;
  long samples = 0;
  std::vector<double> sum_fn, sum_ftau, count;
  // Format 3 on (empty before): sums of the slip velocity, of the sliding
  // contacts and of their F_n sgn(slip) over slip_count contacts
  // (sim/wall_contact.h).
  std::vector<double> sum_slip, sliding, sliding_signed_fn, slip_count;
  double t_first = 0.0, t_last = 0.0;
};

// Nothing when the file has no in-situ map or it holds no sample.
std::optional<InSituWallMapRecord> read_in_situ_wall_map_record(const std::string& path);

// Blocks of the drive per wall grain (sim/observables.h), in time order:
// the in-situ series or one made from the wall-contact rows.
struct WallDriveSeries {
  int phase_bins = 0;
  double block_time = 0.0;  // [s]
  double g = 9.8;           // [m/s^2] of the weights
  std::string source;       // "in-situ" or "wall contacts"
  std::vector<sim::WallDriveBlock> blocks;
};

// The blocks of /observables/wall_drive; nothing when the file has none
// (written before the drive was accumulated) or no block completed.
std::optional<WallDriveSeries> read_in_situ_wall_drive(const std::string& path);

}  // namespace drumseg::io
