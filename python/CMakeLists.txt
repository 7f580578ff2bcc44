# The Python module `drumseg` (pybind11), written to ${PROJECT_BINARY_DIR}/python:
# PYTHONPATH=build/python /usr/bin/python3 -c "import drumseg". Built for
# Debian's interpreter /usr/bin/python3 (it has numpy) unless
# -DPython3_EXECUTABLE=... says otherwise: the first python3 on PATH may be
# another one (a pyenv build without numpy on the project's machines).
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the drumseg module is built for")
endif()
find_package(Python3 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "pybind11 not found: install pybind11-dev (scripts/install-deps.sh) "
                      "or configure with -DDRUMSEG_BUILD_PYTHON=OFF")
endif()

pybind11_add_module(drumseg_python MODULE NO_EXTRAS module.cpp frames.cpp json_to_python.cpp keyword_options.cpp errors.cpp)
set_target_properties(drumseg_python PROPERTIES OUTPUT_NAME drumseg
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(drumseg_python PRIVATE drumseg::theory drumseg::schema drumseg_options)

set(DRUMSEG_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Where `cmake --install` puts the drumseg module, relative to the prefix")
install(TARGETS drumseg_python LIBRARY DESTINATION ${DRUMSEG_PYTHON_INSTALL_DIR})
