# drumseg::options — the one option table of every command and of the
# Python module's keywords: options with their ranges or words, the
# Boost.Program_options description built from them, one check with one
# out-of-range message.
add_library(drumseg_option_table option_table.cpp)
add_library(drumseg::options ALIAS drumseg_option_table)
target_include_directories(drumseg_option_table PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumseg_option_table PUBLIC Boost::program_options drumseg::theory PRIVATE drumseg_options)
