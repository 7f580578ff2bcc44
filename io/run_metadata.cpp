#include "run_metadata.h"

#include "sim/trajectory_reader.h"

namespace drumseg::io {

RunMetadata read_run_metadata(const std::string& path) {
  RunMetadata m;
  m.format = detect_format(path);
  if (m.format != FileFormat::drumseg_hdf5) return m;
  m.parameters = sim::read_parameters(path);
  const auto& params = m.parameters;
  const sim::SimConfig config = sim::from_key_values(params);
  m.drumseg_version = sim::read_creator_version(path);
  m.heavy_density = config.heavy.density;
  m.light_density = config.light.density;
  m.wall_friction = config.grain_wall_friction();
  m.drive_block_time = sim::block_time_in_double_periods(config.block_time, config.frequency);
  for (const char* key : {"case.target_Phi", "case.nominal_Phi"}) {  // the paper's value wins
    const auto it = params.find(key);
    if (it == params.end()) continue;
    try {
      const double v = std::stod(it->second);
      if (v > 0 && v <= 1) {
        m.nominal_Phi = v;
        m.nominal_Phi_source = key;
      }
    } catch (const std::exception&) {
    }
  }
  m.flow_lab = read_in_situ_flow_record(path, InSituFrame::lab);
  m.flow_drum = read_in_situ_flow_record(path, InSituFrame::drum);
  m.legacy_in_situ = has_legacy_in_situ_flow_rate(path);
  m.wall_map = read_in_situ_wall_map_record(path);
  m.drive_series = read_in_situ_wall_drive(path);
  return m;
}

}  // namespace drumseg::io
