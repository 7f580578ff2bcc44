# The drumseg executable: a thin layer of subcommands over the libraries.
add_executable(drumseg main.cpp cli.cpp cmd_theory.cpp cmd_simulate.cpp run_support.cpp paper_cases.cpp cmd_reproduce.cpp cmd_sweep.cpp cmd_analyze.cpp cmd_classify.cpp cmd_report.cpp cmd_state.cpp
               cmd_plot.cpp cmd_verify.cpp)
target_compile_definitions(drumseg PRIVATE DRUMSEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(drumseg PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(drumseg PRIVATE drumseg::theory drumseg::sim drumseg::analysis drumseg::schema drumseg::plots drumseg::report Boost::program_options
                      nlohmann_json::nlohmann_json drumseg_options)

# drumseg export lammps: the pure part (constants, deck, data file) is a small
# library of its own so that its unit test can link it.
add_library(drumseg_lammps_export STATIC lammps_export.cpp)
add_library(drumseg::lammps_export ALIAS drumseg_lammps_export)
target_link_libraries(drumseg_lammps_export PUBLIC drumseg::sim PRIVATE drumseg_options)
target_sources(drumseg PRIVATE cmd_export.cpp)
target_link_libraries(drumseg PRIVATE drumseg::lammps_export)

# What drumseg reproduce runs on (the shipped states, child runs side by
# side): a library so that its unit tests can link it.
add_library(drumseg_reproduce_support STATIC shipped_states.cpp job_runner.cpp)
add_library(drumseg::reproduce_support ALIAS drumseg_reproduce_support)
target_link_libraries(drumseg_reproduce_support PUBLIC drumseg::sim drumseg::schema PRIVATE drumseg_options)
target_link_libraries(drumseg PRIVATE drumseg::reproduce_support)
