# drumseg::plots — the paper's figures drawn with gnuplot through
# gnuplot-iostream (header-only, /usr/include/gnuplot-iostream.h). Only this
# library talks to gnuplot; it renders to files and never needs X.
# gnuplot-iostream.h includes boost/filesystem.hpp (for its temporary files)
# whenever Boost >= 1.46, so it needs Boost::filesystem besides Boost::iostreams.
find_package(Boost 1.74 REQUIRED COMPONENTS iostreams filesystem)

add_library(drumseg_plots terminal.cpp render.cpp style.cpp fig8b.cpp fig3b.cpp fig5.cpp fig6.cpp fig9.cpp fig10.cpp flow_field.cpp
            animation.cpp)
add_library(drumseg::plots ALIAS drumseg_plots)
target_include_directories(drumseg_plots PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumseg_plots PUBLIC drumseg::theory PRIVATE Boost::iostreams Boost::filesystem drumseg_options)
