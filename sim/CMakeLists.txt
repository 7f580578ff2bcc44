# sim/: the vibrating-drum DEM (contact law, walls, neighbour list,
# integrator, initial fill, HDF5 trajectory output).
add_library(drumseg_sim
  contact.cpp
  contact_batch.cpp
  config.cpp
  neighbor_list.cpp
  simulation.cpp
  initial_fill.cpp
  observables.cpp
  run.cpp
  state.cpp
)
add_library(drumseg::sim ALIAS drumseg_sim)
target_include_directories(drumseg_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(drumseg_sim PUBLIC Eigen3::Eigen Boost::program_options OpenMP::OpenMP_CXX drumseg::theory
                      PRIVATE drumseg_options)
# sqrt without the errno branch (nothing here reads errno) and without
# trapping math (nothing here tests floating-point flags): the contact law's
# branches become selects in vector code. No fused multiply-adds: a step's
# result is then the same whichever vector width (contact_batch.cpp) or
# -march the build uses.
target_compile_options(drumseg_sim PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
target_sources(drumseg_sim PRIVATE trajectory_writer.cpp)
target_link_libraries(drumseg_sim PUBLIC drumseg_hdf5)
