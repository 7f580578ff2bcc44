# The dependency graph of docs/DESIGN.md, checked on the sources' own
# #include lines: theory <- options; theory <- sim; theory <- sim_data <- io
# <- analysis <- schema <- report <- app; plots <- report; python -> schema
# (and what schema rests on). io, analysis, schema and python reach sim/ only
# through sim_data's headers (the HDF5 layout, the /parameters reader, the
# in-situ accumulators and what they include), never the simulation.
# analysis holds no JSON and no option tables: those are schema's. Run as
#   cmake -DROOT=<source dir> -P layering_check.cmake
# It prints every include that breaks a rule and fails when there is one.
if(NOT ROOT)
  message(FATAL_ERROR "pass -DROOT=<source dir>")
endif()

# sim_data's headers (sim/CMakeLists.txt, drumseg_sim_data).
set(sim_data_headers config.h contact.h content_digest.h frame_digest.h hdf5_io.h lammps_contact.h observables.h species.h trajectory_layout.h
    trajectory_reader.h wall_contact.h)
# What each folder may include of ours, besides its own files.
set(allowed_theory "")
set(allowed_options theory)
set(allowed_sim theory options)
set(allowed_plots theory)
set(allowed_io theory sim)  # sim: sim_data's headers only, below
set(allowed_analysis theory options sim io)
set(allowed_schema theory options sim io analysis)
set(allowed_report theory options io analysis schema plots)
set(allowed_python theory options sim io analysis schema)
set(folders theory options sim plots io analysis schema report python)
# Headers no file of a folder includes: JSON and option parsing stay out of analysis.
set(forbidden_analysis "nlohmann/json.hpp" "boost/program_options.hpp")

set(violations "")
list(JOIN sim_data_headers ", " sim_data_text)
foreach(folder IN LISTS folders)
  list(JOIN allowed_${folder} ", " allowed_text_${folder})
endforeach()

# The quoted includes of a file, as a list.
function(quoted_includes file out)
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]+\"")
  set(result "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]+\"([^\"]+)\".*" "\\1" inc "${line}")
    list(APPEND result "${inc}")
  endforeach()
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

foreach(folder IN LISTS folders)
  file(GLOB sources "${ROOT}/${folder}/*.h" "${ROOT}/${folder}/*.cpp")
  foreach(src IN LISTS sources)
    foreach(header IN LISTS forbidden_${folder})
      file(STRINGS "${src}" hits REGEX "^[ \t]*#[ \t]*include[ \t]+<${header}>")
      if(hits)
        list(APPEND violations "${src}: includes <${header}> (not in ${folder}/: that is schema/'s job)")
      endif()
    endforeach()
    quoted_includes("${src}" incs)
    foreach(inc IN LISTS incs)
      if(NOT inc MATCHES "/")
        # A file of the same folder (or a generated header in the build tree).
        if(NOT EXISTS "${ROOT}/${folder}/${inc}" AND NOT inc MATCHES "^drumseg_version\\.h$")
          list(APPEND violations "${src}: \"${inc}\" is not a file of ${folder}/")
        endif()
        continue()
      endif()
      string(REGEX REPLACE "/.*" "" top "${inc}")
      string(REGEX REPLACE "^[^/]*/" "" rest "${inc}")
      if(top STREQUAL folder)
        continue()
      endif()
      list(FIND allowed_${folder} "${top}" ok)
      if(ok EQUAL -1)
        list(APPEND violations "${src}: includes \"${inc}\" (${folder}/ may include only: ${allowed_text_${folder}})")
      elseif(top STREQUAL "sim" AND NOT folder STREQUAL "sim")
        list(FIND sim_data_headers "${rest}" in_data)
        if(in_data EQUAL -1)
          list(APPEND violations "${src}: includes \"${inc}\", not a sim_data header (${sim_data_text})")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()

# sim_data's headers themselves include only sim_data headers (so that
# including one never pulls in the simulation).
foreach(h IN LISTS sim_data_headers)
  if(NOT EXISTS "${ROOT}/sim/${h}")
    list(APPEND violations "sim/${h}: listed as a sim_data header but missing")
    continue()
  endif()
  quoted_includes("${ROOT}/sim/${h}" incs)
  foreach(inc IN LISTS incs)
    string(REGEX REPLACE "^sim/" "" name "${inc}")
    list(FIND sim_data_headers "${name}" in_data)
    if(in_data EQUAL -1 AND NOT inc MATCHES "^theory/")
      list(APPEND violations "sim/${h}: includes \"${inc}\", not a sim_data header")
    endif()
  endforeach()
endforeach()

if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "layering broken:\n  ${text}")
endif()
message(STATUS "layering: theory <- options, sim; sim_data <- io <- analysis <- schema <- report; plots <- report; python -> schema; sim_data headers only outside sim/: ok")
