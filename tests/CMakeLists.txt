# One GoogleTest executable per tested header. Slow physics tests carry the
# label "slow" (ctest -LE slow skips them; the README's test command runs all).
find_package(GTest REQUIRED)
include(GoogleTest)

function(drumseg_add_test name)
  cmake_parse_arguments(T "" "" "LIBS;LABELS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main drumseg_options)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Test suites named *Slow carry the label "slow" as well; those named
  # *Serial run alone (they measure something the other tests share, such as
  # the free disk space).
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 TEST_FILTER "-*Slow.*:*Serial.*"
                       PROPERTIES LABELS "${T_LABELS}")
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 TEST_FILTER "*Serial.*"
                       PROPERTIES LABELS "${T_LABELS}" RUN_SERIAL TRUE)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 TEST_FILTER "*Slow.*"
                       PROPERTIES LABELS "slow;${T_LABELS}")
endfunction()

# --- theory/ ---
drumseg_add_test(theory_geometry_test LIBS drumseg::theory)
drumseg_add_test(theory_wall_drive_test LIBS drumseg::theory GSL::gsl)
drumseg_add_test(theory_measured_load_drive_test LIBS drumseg::theory)
drumseg_add_test(theory_buoyancy_test LIBS drumseg::theory)
drumseg_add_test(theory_number_text_test LIBS drumseg::theory)
# --- plots/ ---
drumseg_add_test(plots_terminal_test LIBS drumseg::plots)
drumseg_add_test(plots_fig8b_test LIBS drumseg::plots)
# --- app (end-to-end CLI tests) ---
drumseg_add_test(app_theory_cli_test LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(app_theory_cli_test PRIVATE DRUMSEG_EXE="$<TARGET_FILE:drumseg>")
add_dependencies(app_theory_cli_test drumseg)
drumseg_add_test(app_help_test)
target_compile_definitions(app_help_test PRIVATE DRUMSEG_EXE="$<TARGET_FILE:drumseg>")
add_dependencies(app_help_test drumseg)
drumseg_add_test(app_options_cli_test)
target_compile_definitions(app_options_cli_test PRIVATE DRUMSEG_EXE="$<TARGET_FILE:drumseg>")
add_dependencies(app_options_cli_test drumseg)
# --- sim/ ---
drumseg_add_test(sim_contact_test LIBS drumseg::sim)
drumseg_add_test(sim_config_test LIBS drumseg::sim)
drumseg_add_test(sim_contact_batch_test LIBS drumseg::sim)
# compared bit for bit with the scalar law: no fused multiply-adds, as in sim/
target_compile_options(sim_contact_batch_test PRIVATE -ffp-contract=off)
drumseg_add_test(sim_neighbor_list_test LIBS drumseg::sim)
drumseg_add_test(sim_simulation_test LIBS drumseg::sim)
drumseg_add_test(sim_polydisperse_test LIBS drumseg::sim)
drumseg_add_test(sim_time_step_test LIBS drumseg::sim)
drumseg_add_test(sim_pass_split_test LIBS drumseg::sim)
drumseg_add_test(sim_schedule_test LIBS drumseg::sim)
drumseg_add_test(sim_team_chooser_test LIBS drumseg::sim)
drumseg_add_test(sim_spin_barrier_test LIBS drumseg::sim)
drumseg_add_test(sim_observables_test LIBS drumseg::sim)
drumseg_add_test(sim_trajectory_files_test LIBS drumseg::sim drumseg_hdf5)
drumseg_add_test(sim_target_fill_test LIBS drumseg::sim drumseg::schema)
drumseg_add_test(sim_fill_count_search_test LIBS drumseg::sim)
drumseg_add_test(app_simulate_cli_test LIBS drumseg::sim)
target_compile_definitions(app_simulate_cli_test PRIVATE DRUMSEG_EXE="$<TARGET_FILE:drumseg>"
                           KILL_AT_WRITE_LIB="$<TARGET_FILE:kill_at_write>")
add_dependencies(app_simulate_cli_test drumseg kill_at_write)
# Preloaded by app_simulate_cli_test to kill drumseg at a chosen write.
add_library(kill_at_write SHARED kill_at_write.cpp)
target_link_libraries(kill_at_write PRIVATE ${CMAKE_DL_LIBS})
drumseg_add_test(app_state_cli_test LIBS drumseg::sim)
target_compile_definitions(app_state_cli_test PRIVATE DRUMSEG_EXE="$<TARGET_FILE:drumseg>")
add_dependencies(app_state_cli_test drumseg)
drumseg_add_test(app_reproduce_cli_test LIBS drumseg::sim)
target_compile_definitions(app_reproduce_cli_test PRIVATE DRUMSEG_EXE="$<TARGET_FILE:drumseg>")
add_dependencies(app_reproduce_cli_test drumseg)
drumseg_add_test(app_sweep_cli_test LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(app_sweep_cli_test PRIVATE DRUMSEG_EXE="$<TARGET_FILE:drumseg>")
add_dependencies(app_sweep_cli_test drumseg)
# h5py and the XDMF XML, as an outside user reads them (Python 3 + h5py).
add_test(NAME h5md_file_setup
         COMMAND drumseg simulate --light.count 50 --heavy.count 50 --duration 0.05 --quiet --force
                 --output.wall_sample_interval 0.005 --out ${CMAKE_CURRENT_BINARY_DIR}/h5md_check.h5)
set_tests_properties(h5md_file_setup PROPERTIES FIXTURES_SETUP h5md_file)
add_test(NAME h5md_read_by_h5py
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_h5md.py
                 ${CMAKE_CURRENT_BINARY_DIR}/h5md_check.h5 ${CMAKE_CURRENT_BINARY_DIR}/h5md_check.xdmf)
set_tests_properties(h5md_read_by_h5py PROPERTIES FIXTURES_REQUIRED h5md_file)
# --- analysis/ ---
drumseg_add_test(analysis_classify_test LIBS drumseg::schema drumseg::sim ZLIB::ZLIB)
drumseg_add_test(analysis_ensemble_test LIBS drumseg::schema)
drumseg_add_test(schema_field_list_test LIBS drumseg::schema)
drumseg_add_test(schema_run_record_upgrade_test LIBS drumseg::schema)
target_compile_definitions(schema_run_record_upgrade_test PRIVATE DRUMSEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
drumseg_add_test(analysis_drive_model_scores_test LIBS drumseg::analysis)
drumseg_add_test(analysis_steady_state_test LIBS drumseg::schema drumseg::sim)
drumseg_add_test(analysis_in_situ_test LIBS drumseg::schema drumseg::sim)
drumseg_add_test(analysis_run_metadata_test LIBS drumseg::schema drumseg::sim ZLIB::ZLIB)
drumseg_add_test(analysis_flow_estimators_test LIBS drumseg::schema drumseg::sim ZLIB::ZLIB)
drumseg_add_test(analysis_measures_test LIBS drumseg::schema)
drumseg_add_test(analysis_flow_units_test LIBS drumseg::schema)
drumseg_add_test(analysis_flow_field_test LIBS drumseg::schema)
drumseg_add_test(analysis_wall_slip_test LIBS drumseg::schema)
drumseg_add_test(analysis_blocking_test LIBS drumseg::schema)
drumseg_add_test(analysis_gap_layering_test LIBS drumseg::schema)
drumseg_add_test(analysis_window_accumulators_test LIBS drumseg::analysis)
drumseg_add_test(io_atomic_file_test LIBS drumseg::io)
drumseg_add_test(io_staged_directory_test LIBS drumseg::io)
drumseg_add_test(analysis_bond_order_test LIBS drumseg::schema)
drumseg_add_test(analysis_bed_structure_test LIBS drumseg::schema)
drumseg_add_test(analysis_wall_drive_test LIBS drumseg::schema)
drumseg_add_test(analysis_wall_load_drive_test LIBS drumseg::schema)
drumseg_add_test(analysis_readers_test LIBS drumseg::schema drumseg::sim ZLIB::ZLIB)
drumseg_add_test(analysis_theory_comparison_test LIBS drumseg::schema)
drumseg_add_test(analysis_zero_crossings_test LIBS drumseg::schema)
drumseg_add_test(analysis_paper_cases_test LIBS drumseg::schema)
drumseg_add_test(options_option_table_test LIBS drumseg::options)
drumseg_add_test(data_case_files_test LIBS drumseg::schema drumseg::sim_data)
target_compile_definitions(data_case_files_test PRIVATE DRUMSEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
drumseg_add_test(app_analysis_cli_test LIBS nlohmann_json::nlohmann_json drumseg::sim ZLIB::ZLIB)
target_compile_definitions(app_analysis_cli_test PRIVATE DRUMSEG_EXE="$<TARGET_FILE:drumseg>")
add_dependencies(app_analysis_cli_test drumseg)
# --- plots/ figures ---
drumseg_add_test(plots_figures_test LIBS drumseg::plots)
# --- export ---
drumseg_add_test(app_export_test LIBS drumseg::lammps_export drumseg::schema nlohmann_json::nlohmann_json)
drumseg_add_test(app_reproduce_support_test LIBS drumseg::reproduce_support)
target_include_directories(app_reproduce_support_test PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_compile_definitions(app_export_test PRIVATE DRUMSEG_EXE="$<TARGET_FILE:drumseg>")
add_dependencies(app_export_test drumseg)
# --- report ---
drumseg_add_test(report_document_test LIBS drumseg::report)
drumseg_add_test(report_long_runs_test LIBS drumseg::report)
target_compile_definitions(report_long_runs_test PRIVATE DRUMSEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
drumseg_add_test(report_verdict_panel_test LIBS drumseg::report)
drumseg_add_test(report_ensembles_test LIBS drumseg::report)
drumseg_add_test(report_write_report_test LIBS drumseg::report drumseg::sim)
drumseg_add_test(report_plate_view_test LIBS drumseg::report)
# The report's HTML in headless Chromium (skipped when none is installed).
add_test(NAME report_render_in_chromium
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report_render_test.py $<TARGET_FILE:drumseg>
                 ${PROJECT_SOURCE_DIR}/data/results/science/report/report.json ${CMAKE_CURRENT_BINARY_DIR}/report_render)
set_tests_properties(report_render_in_chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
drumseg_add_test(report_varied_parameters_test LIBS drumseg::report)
drumseg_add_test(report_run_summary_test LIBS drumseg::report)
target_compile_definitions(report_run_summary_test PRIVATE DRUMSEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
drumseg_add_test(analysis_run_record_test LIBS drumseg::report drumseg::sim ZLIB::ZLIB)
drumseg_add_test(app_report_test LIBS nlohmann_json::nlohmann_json drumseg::sim ZLIB::ZLIB)
target_compile_definitions(app_report_test PRIVATE DRUMSEG_EXE="$<TARGET_FILE:drumseg>")
add_dependencies(app_report_test drumseg)
# --- the Python module (pytest, with the interpreter the module is built for) ---
if(DRUMSEG_BUILD_PYTHON)
  set(DRUMSEG_PYTHON_TEST_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "DRUMSEG_EXE=$<TARGET_FILE:drumseg>"
      "DRUMSEG_H5=${CMAKE_CURRENT_BINARY_DIR}/h5md_check.h5" "MPLBACKEND=Agg")
  # -rs prints the reason of a skipped test ("SKIPPED [1] ...: pvbatch is not installed"); a file of
  # which every test was skipped exits 77 (conftest.py) and CTest reports it skipped.
  foreach(name theory open analyze examples sweep_jobs paraview data_summaries)
    add_test(NAME python_${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${name}.py)
    set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${DRUMSEG_PYTHON_TEST_ENV}" FIXTURES_REQUIRED h5md_file
                         SKIP_RETURN_CODE 77)
  endforeach()
endif()

# The folders' dependency graph (docs/DESIGN.md) on the sources' includes.
add_test(NAME layering_check COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P
                                     ${CMAKE_CURRENT_SOURCE_DIR}/layering_check.cmake)
