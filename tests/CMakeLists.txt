# One GoogleTest executable per tested header. Slow physics tests carry the
# label "slow" (ctest -LE slow skips them; the README's test command runs all).
find_package(GTest REQUIRED)
include(GoogleTest)

function(drumseg_add_test name)
  cmake_parse_arguments(T "" "" "LIBS;LABELS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main drumseg_options)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
endfunction()

# --- theory/ ---
drumseg_add_test(theory_geometry_test LIBS drumseg::theory)
drumseg_add_test(theory_wall_drive_test LIBS drumseg::theory GSL::gsl)
drumseg_add_test(theory_buoyancy_test LIBS drumseg::theory)
# --- app (end-to-end CLI tests) ---
# --- sim/ ---
