# The drumseg executable: a thin layer of subcommands over the libraries.
add_executable(drumseg main.cpp cli.cpp cmd_theory.cpp cmd_simulate.cpp cmd_analyze.cpp cmd_classify.cpp)
target_include_directories(drumseg PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(drumseg PRIVATE drumseg::theory drumseg::sim drumseg::analysis drumseg::plots Boost::program_options
                      nlohmann_json::nlohmann_json drumseg_options)
