// What analyze() takes from a drumseg file besides its frames and wall
// contacts: the run's config values it needs, the nominal Phi it names and
// the in-situ averages it stored (in_situ_records.h), read once when the file is
// opened. A LAMMPS dump carries none of these: RunMetadata{}.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>

#include "in_situ_records.h"
#include "open_trajectory.h"
#include "sim/trajectory_layout.h"

namespace drumseg::io {

// The keys of a run's own record in /parameters (sim/trajectory_layout.h).
namespace provenance = sim::layout::provenance;

struct RunMetadata {
  FileFormat format = FileFormat::lammps_dump;
  std::map<std::string, std::string> parameters;  // /parameters (sim/trajectory_reader.h)
  std::string drumseg_version;                    // of the drumseg that wrote the file
  double heavy_density = std::numeric_limits<double>::quiet_NaN();  // [kg/m^3], the config's
  double light_density = std::numeric_limits<double>::quiet_NaN();
  double wall_friction = std::numeric_limits<double>::quiet_NaN();  // the config's grain-wall friction
  // The paper's Phi the run names: case.nominal_Phi, else case.target_Phi
  // (a run filled to a target); NaN when it names none in (0, 1].
  double nominal_Phi = std::numeric_limits<double>::quiet_NaN();
  std::string nominal_Phi_source;  // the key it came from
  // The blocks the wall-contact rows are measured in: the run's
  // output.block_time in whole double periods (sim/observables.h).
  double drive_block_time = 1.0;
  std::optional<InSituFlowRecord> flow_lab, flow_drum;
  bool legacy_in_situ = false;  // format 1's mixed in-situ flow rate is present (ignored)
  std::optional<InSituWallMapRecord> wall_map;
  std::optional<WallDriveSeries> drive_series;
};

// The metadata of a trajectory file: a drumseg file's, or RunMetadata{} for
// a dump. Throws std::invalid_argument when the file does not exist and
// std::runtime_error naming it when its parameters or averages are unreadable.
RunMetadata read_run_metadata(const std::string& path);

}  // namespace drumseg::io
