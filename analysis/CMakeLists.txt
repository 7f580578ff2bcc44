# drumseg::analysis — readers for drumseg HDF5 trajectories and LAMMPS /
# LIGGGHTS text dumps (plain or gzip), streaming one frame at a time, and
# pure measures on the frames: mass centres, local flow rates Q_z,j and Q̄
# (frame and stroboscopic estimates), wall-force maps, segregation indices,
# measured filling, the order of the bed (layering across the gap, q6
# crystalline fraction) and its lateral segregation, and the pattern
# classifier.
find_package(Threads REQUIRED)  # line_reader: decompression in its own thread
add_library(drumseg_analysis
  drum_description.cpp
  hdf5_reader.cpp
  line_reader.cpp
  dump_reader.cpp
  frame_check.cpp
  open_trajectory.cpp
  run_metadata.cpp
  in_situ.cpp
  bed_measures.cpp
  flow_rate.cpp
  flow_units.cpp
  stroboscopic.cpp
  flow_field.cpp
  period_mean.cpp
  blocking.cpp
  segregation.cpp
  gap_layering.cpp
  bond_order.cpp
  bed_structure.cpp
  wall_forces.cpp
  wall_drive_measure.cpp
  wall_load_drive.cpp
  wall_slip.cpp
  classify.cpp
  ensemble.cpp
  recorded_frames.cpp
  analyze.cpp
  json_fields.cpp
  run_record.cpp
  options.cpp
  option_table.cpp
  steady_state.cpp
  theory_comparison.cpp
  zero_crossings.cpp
  paper_cases.cpp
)
add_library(drumseg::analysis ALIAS drumseg_analysis)
target_include_directories(drumseg_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumseg_analysis
  PUBLIC drumseg::theory drumseg::sim_data drumseg_hdf5 nlohmann_json::nlohmann_json Boost::program_options
  PRIVATE isal Threads::Threads drumseg_options)
