#include "trajectory_reader.h"

#include "hdf5_io.h"
#include "trajectory_layout.h"

namespace drumseg::sim {

std::map<std::string, std::string> read_parameters(const std::string& path) {
  return hdf5::with_hdf5_errors(path, [&] {
    H5::H5File f(path, H5F_ACC_RDONLY);
    return hdf5::string_attributes(f.openGroup(layout::kParameters));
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
    H5::Attribute a = g.openAttribute("version");
    std::string v;
    a.read(a.getStrType(), v);
    return v;
  } catch (const H5::Exception&) {
    return "";
  }
}

}  // namespace drumseg::sim
