#include "trajectory_reader.h"

#include "hdf5_io.h"
#include "trajectory_layout.h"

namespace drumseg::sim {

std::map<std::string, std::string> read_parameters(const std::string& path) {
  return hdf5::with_hdf5_errors(path, [&] {
    H5::H5File f(path, H5F_ACC_RDONLY);
    std::map<std::string, std::string> kv;
    try {
      const auto [slot, seq] = hdf5::newest_checkpoint_slot(f);
      if (seq >= 0 && f.openGroup(slot).nameExists(layout::checkpoint::kParameters))
        kv = hdf5::get_string_map(f.openGroup(slot), layout::checkpoint::kParameters);
    } catch (const H5::Exception&) {
      kv.clear();  // a damaged checkpoint: /parameters alone
    }
    if (kv.empty()) return hdf5::checked_parameters(f.openGroup(layout::kParameters), path);
    // The run's own keys written at its end (run.wall_seconds, ...) are in
    // /parameters only; a damaged /parameters does not hide the slot's copy.
    try {
      for (auto& [k, v] : hdf5::checked_parameters(f.openGroup(layout::kParameters), path)) kv.emplace(k, v);
    } catch (const H5::Exception&) {
    } catch (const std::runtime_error&) {  // its digest does not match: the slot's copy alone
    }
    return kv;
  });
}

SimConfig read_config(const std::string& path) { return from_key_values(read_parameters(path)); }

std::string read_creator_version(const std::string& path) {
  try {
    H5::Exception::dontPrint();
    H5::H5File f(path, H5F_ACC_RDONLY);
    if (!f.nameExists(layout::kCreator)) return "";
    H5::Group g = f.openGroup(layout::kCreator);
    if (!g.attrExists("version")) return "";
    const hdf5::ReadTimeBound bound(path + ": reading the version of the drumseg that wrote it");
    return hdf5::string_value(g.openAttribute("version"));
  } catch (const std::runtime_error&) {  // a damaged version names no version
    H5Eclear2(H5E_DEFAULT);
    return "";
  } catch (const H5::Exception&) {
    H5Eclear2(H5E_DEFAULT);  // as hdf5::with_hdf5_errors does
    return "";
  }
}

bool run_complete(const std::string& path) {
  try {
    H5::Exception::dontPrint();
    return hdf5::file_complete(H5::H5File(path, H5F_ACC_RDONLY));
  } catch (const H5::Exception&) {
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
}

}  // namespace drumseg::sim
