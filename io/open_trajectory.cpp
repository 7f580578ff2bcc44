#include "open_trajectory.h"

#include <filesystem>
#include <stdexcept>

namespace drumseg::io {

const char* to_string(FileFormat f) { return f == FileFormat::drumseg_hdf5 ? "drumseg-hdf5" : "lammps-dump"; }

std::optional<FileFormat> file_format_from(const std::string& name) {
  for (const FileFormat f : {FileFormat::drumseg_hdf5, FileFormat::lammps_dump})
    if (name == to_string(f)) return f;
  return std::nullopt;
}

FileFormat detect_format(const std::string& path) {
  if (std::filesystem::is_directory(path))
    throw std::invalid_argument(path + ": is a directory, not a trajectory file");
  if (!std::filesystem::is_regular_file(path)) throw std::invalid_argument(path + ": no such file");
  return is_hdf5_file(path) ? FileFormat::drumseg_hdf5 : FileFormat::lammps_dump;
}

std::unique_ptr<FrameSource> open_frames(const std::string& path, const DumpOptions& dump_options, WarningSink warn) {
  if (detect_format(path) == FileFormat::drumseg_hdf5) return std::make_unique<Hdf5FrameSource>(path, warn);
  return std::make_unique<DumpFrameSource>(path, dump_options, warn);
}

std::unique_ptr<WallContactSource> open_wall_contacts(const std::string& path) {
  if (detect_format(path) != FileFormat::drumseg_hdf5) return nullptr;
  auto source = std::make_unique<Hdf5WallContactSource>(path);
  if (source->rows() == 0) return nullptr;
  return source;
}

}  // namespace drumseg::io
