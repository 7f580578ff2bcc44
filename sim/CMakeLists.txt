# sim/: the vibrating-drum DEM (contact law, walls, neighbour list,
# integrator, initial fill, HDF5 trajectory output), in two libraries:
#
# drumseg::sim_data — what a run is and stores, without the simulation: the
# config, the contact constants (and LAMMPS's for the same model), the in-situ accumulators (observables.h),
# the HDF5 layout (trajectory_layout.h, content_digest.h, frame_digest.h), its HDF5 helpers and the reader of
# /parameters. analysis/ depends on this one only.
add_library(drumseg_sim_data
  config.cpp
  contact.cpp
  lammps_contact.cpp
  observables.cpp
  hdf5_io.cpp
  trajectory_reader.cpp
)
add_library(drumseg::sim_data ALIAS drumseg_sim_data)
target_include_directories(drumseg_sim_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(Threads REQUIRED)  # hdf5_io: the read time bound's watchdog
target_link_libraries(drumseg_sim_data PUBLIC Eigen3::Eigen Boost::program_options drumseg::theory drumseg_hdf5
                      PRIVATE Threads::Threads drumseg_options)

# drumseg::sim — the simulation and its output: Simulation, the fill, the run
# loop, the H5MD writer, the checkpoint and the XDMF sidecar.
add_library(drumseg_sim
  neighbor_list.cpp
  contact_batch.cpp
  grain_store.cpp
  simulation.cpp
  initial_fill.cpp
  fill_count_search.cpp
  pass_split.cpp
  run.cpp
  state.cpp
  trajectory_writer.cpp
  checkpoint.cpp
  stored_end_of_file.cpp
  xdmf.cpp
)
add_library(drumseg::sim ALIAS drumseg_sim)
target_include_directories(drumseg_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(drumseg_sim PUBLIC drumseg::sim_data OpenMP::OpenMP_CXX drumseg::theory drumseg_hdf5
                      PRIVATE drumseg_options)
# sqrt without the errno branch (nothing here reads errno) and without
# trapping math (nothing here tests floating-point flags): the contact law's
# branches become selects in vector code. No fused multiply-adds: a step's
# result is then the same whichever vector width (contact_batch.cpp) or
# -march the build uses.
foreach(target drumseg_sim_data drumseg_sim)
  target_compile_options(${target} PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
endforeach()
