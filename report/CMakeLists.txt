# drumseg::report — the theory-vs-simulation report: one analysis pass per
# run (run_data), the run summary and report.json both ways (run_summary,
# figure_data), Fig. 10's data (qbar_curves), the document model and its
# markdown / HTML rendering (document), the sections and the figures.
add_library(drumseg_report
  text.cpp
  document.cpp
  run_summary.cpp
  run_data.cpp
  figure_data.cpp
  qbar_curves.cpp
  sections.cpp
  drive_models_section.cpp
  varied_parameters.cpp
  figures.cpp
  verdict_panel.cpp
  long_runs.cpp
  ensembles.cpp
  plate_view.cpp
  write_report.cpp
)
add_library(drumseg::report ALIAS drumseg_report)
target_include_directories(drumseg_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumseg_report
  PUBLIC drumseg::analysis drumseg::schema drumseg::theory drumseg::plots nlohmann_json::nlohmann_json
  PRIVATE drumseg_options)
