// Opens a trajectory file by its content: drumseg HDF5 (the HDF5 signature)
// or a LAMMPS / LIGGGHTS text dump, plain or gzip (anything else). Dump
// options (drum description, dt, species types) apply to dumps only: a
// drumseg file carries its own drum and species.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "dump_reader.h"
#include "frame.h"
#include "hdf5_reader.h"

namespace drumseg::io {

enum class FileFormat { drumseg_hdf5, lammps_dump };
// "drumseg-hdf5", "lammps-dump" (the names summary.json and report.json use).
const char* to_string(FileFormat f);
// The format of that name; nothing for another text.
std::optional<FileFormat> file_format_from(const std::string& name);

// Throws std::invalid_argument when the file does not exist.
FileFormat detect_format(const std::string& path);

std::unique_ptr<FrameSource> open_frames(const std::string& path, const DumpOptions& dump_options,
                                         WarningSink warn = stderr_warnings());

// The wall-contact rows of a drumseg file; null for a dump or a file without
// them.
std::unique_ptr<WallContactSource> open_wall_contacts(const std::string& path);

}  // namespace drumseg::io
