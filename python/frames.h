// drumseg.open(path, **reader_options): a trajectory file (drumseg HDF5 or a
// LAMMPS / LIGGGHTS dump, plain or gzip) as an iterator of Frame objects,
// read one at a time by the library's readers (io/open_trajectory.h).
// A Frame owns its arrays: x, y, z, vx, vy, vz, vz_lab (drum frame, SI) and
// the grain table's id, species (drumseg.LIGHT, drumseg.HEAVY: sim/species.h), radius, mass are
// read-only numpy views without copies; positions and velocities are (N, 3)
// arrays assembled from them (one copy each).
#pragma once

#include <pybind11/pybind11.h>

namespace drumseg::python {

void bind_frames(pybind11::module_& m);

}  // namespace drumseg::python
