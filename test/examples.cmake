# CTest: installs this build into a fresh prefix, builds examples/ against it
# with find_package(Renka 0.1 REQUIRED), and runs each example on a mesh (the
# first twice: linked to Renka::compiled and header-only, the same output); with
# PYTHON (the interpreter) set, imports the installed package renka from
# PREFIX/PYTHON_DIR and smooths a mesh with it.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DMESH=... -DCAD_MESH=...
#         [-DPYTHON=... -DPYTHON_DIR=...] -P test/examples.cmake
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR MESH CAD_MESH)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "examples.cmake: ${var} is not set")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples" -B "${WORK_DIR}/build" -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix
    -DCMAKE_BUILD_TYPE=Release -DRENKA_EXAMPLES_HEADER_ONLY_TWIN=ON)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build" -j 2)
run("${WORK_DIR}/build/basic_smoothing" "${MESH}" "${WORK_DIR}/basic.off")
# the run compiled once in Renka::compiled and the same run instantiated header-only agree to the bit
run("${WORK_DIR}/build/basic_smoothing_header_only" "${MESH}" "${WORK_DIR}/basic_header_only.off")
file(SHA256 "${WORK_DIR}/basic.off" compiled_sum)
file(SHA256 "${WORK_DIR}/basic_header_only.off" header_only_sum)
if(NOT compiled_sum STREQUAL header_only_sum)
  message(FATAL_ERROR "basic_smoothing: Renka::compiled and the header-only build give different outputs")
endif()
run("${WORK_DIR}/build/remeshing_pipeline" "${CAD_MESH}" "${WORK_DIR}/pipeline.off")
run("${WORK_DIR}/build/polyhedron_densities" "${MESH}" "${WORK_DIR}/curvature.off" curvature)
run("${WORK_DIR}/build/polyhedron_densities" "${MESH}" "${WORK_DIR}/feature_size.off" feature-size)
foreach(out basic pipeline curvature feature_size)
  if(NOT EXISTS "${WORK_DIR}/${out}.off")
    message(FATAL_ERROR "no output ${out}.off")
  endif()
endforeach()
if(PYTHON)
  set(site "${WORK_DIR}/prefix/${PYTHON_DIR}")
  foreach(f __init__.py __init__.pyi py.typed)
    if(NOT EXISTS "${site}/renka/${f}")
      message(FATAL_ERROR "cmake --install did not put renka/${f} in ${site}")
    endif()
  endforeach()
  run(${CMAKE_COMMAND} -E env PYTHONPATH=${site} PYTHONDONTWRITEBYTECODE=1 ${PYTHON}
      "${SOURCE_DIR}/test/python/installed_check.py" "${site}")
endif()
