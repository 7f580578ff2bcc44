# drumseg::io — the readers: drumseg HDF5 trajectories and LAMMPS / LIGGGHTS
# text dumps (plain or gzip, inflated in their own thread), streamed one
# frame at a time as a FrameSource (frame.h, the seam the measures read);
# the frames' checks, frames kept in memory, the drum description of a
# dump, a run's metadata and its stored in-situ records.
find_package(Threads REQUIRED)  # line_reader: decompression in its own thread
add_library(drumseg_io
  drum_description.cpp
  hdf5_reader.cpp
  line_reader.cpp
  dump_reader.cpp
  frame_check.cpp
  open_trajectory.cpp
  recorded_frames.cpp
  in_situ_records.cpp
  run_metadata.cpp
  atomic_file.cpp
  staged_directory.cpp
  run_check.cpp
)
add_library(drumseg::io ALIAS drumseg_io)
target_include_directories(drumseg_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumseg_io PUBLIC drumseg::theory drumseg::sim_data drumseg_hdf5
                      PRIVATE isal Threads::Threads drumseg_options)
