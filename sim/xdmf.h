// The XDMF sidecar of a trajectory: an XML file that ParaView and OVITO open,
// pointing at the positions, velocities, species and radii in the HDF5 file
// (trajectory_layout.h) frame by frame, with each frame's time.
#pragma once

#include <string>
#include <vector>

namespace drumseg::sim {

// Writes `xdmf_path` for the HDF5 file `h5_path` (named by its file name,
// so that the two can move together) of `grains` grains and these frame
// times. Throws std::runtime_error when the file cannot be written.
void write_xdmf(const std::string& xdmf_path, const std::string& h5_path, int grains,
                const std::vector<double>& frame_times);

}  // namespace drumseg::sim
