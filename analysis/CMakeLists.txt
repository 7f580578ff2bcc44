# drumseg::analysis — pure measures on the frames io/ reads: mass centres,
# local flow rates Q_z,j and Q̄ (frame and stroboscopic estimates, the
# in-situ records' estimates), wall-force maps and drives, segregation
# indices, measured filling, the order of the bed (layering across the gap,
# q6 crystalline fraction) and its lateral segregation, the pattern
# classifier and analyze(), which runs them over one file.
add_library(drumseg_analysis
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
  pattern.cpp
  ensemble.cpp
  window_accumulators.cpp
  analyze.cpp
  run_record.cpp
  drive_model_scores.cpp
  steady_state.cpp
  theory_comparison.cpp
  zero_crossings.cpp
  paper_cases.cpp
)
add_library(drumseg::analysis ALIAS drumseg_analysis)
target_include_directories(drumseg_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumseg_analysis
  PUBLIC drumseg::io drumseg::options drumseg::theory drumseg::sim_data
  PRIVATE drumseg_hdf5 drumseg_options)
