# drumseg::theory — closed forms of the paper: filling geometry, the
# period-averaged tangential wall drive (Eq. 4) and buoyancy (Eq. 5).
# Pure functions; depends on nothing else of drumseg. table.h: the table of
# `drumseg theory --json` (JSON), shared with the Python module.
add_library(drumseg_theory number_text.cpp geometry.cpp wall_drive.cpp measured_load_drive.cpp buoyancy.cpp table.cpp)
add_library(drumseg::theory ALIAS drumseg_theory)
target_include_directories(drumseg_theory PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumseg_theory PUBLIC nlohmann_json::nlohmann_json PRIVATE drumseg_options)
