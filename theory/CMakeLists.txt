# drumseg::theory — closed forms of the paper: filling geometry, the
# period-averaged tangential wall drive (Eq. 4) and buoyancy (Eq. 5).
# Pure functions; depends on nothing else of drumseg.
add_library(drumseg_theory geometry.cpp wall_drive.cpp buoyancy.cpp)
add_library(drumseg::theory ALIAS drumseg_theory)
target_include_directories(drumseg_theory PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumseg_theory PRIVATE drumseg_options)
