# For each models/*.yaml: the header as eomgen_generate() makes it,
# `eomgen derive MODEL --cpp NAME.hpp --quiet`, and the JSON by a run of its own,
# `eomgen derive MODEL --json NAME.json --quiet` (each output is the same bytes
# whatever else a run writes; tests/determinism_test.sh checks that).
#   MODE=write: into SOURCE_DIR/generated (the regenerate target);
#   MODE=check: into WORK_DIR, then compared byte for byte with SOURCE_DIR/generated
#               (fails, naming the files, when they differ or are missing).
# cmake -DEOMGEN=... -DSOURCE_DIR=... -DMODE=write|check [-DWORK_DIR=...] -P check_generated.cmake
file(GLOB models "${SOURCE_DIR}/models/*.yaml")
list(FILTER models EXCLUDE REGEX "\\.[^/]*\\.yaml$")  # models/NAME.expected.yaml etc. are not models
list(SORT models)
if(MODE STREQUAL "write")
  set(out "${SOURCE_DIR}/generated")
else()
  set(out "${WORK_DIR}")
endif()
file(MAKE_DIRECTORY "${out}")
set(stale)
foreach(model ${models})
  get_filename_component(stem "${model}" NAME_WE)
  foreach(output "--cpp;${out}/${stem}.hpp" "--json;${out}/${stem}.json")
    execute_process(COMMAND "${EOMGEN}" derive "${model}" ${output} --quiet RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "eomgen failed on ${model} (exit ${rc})")
    endif()
  endforeach()
  if(NOT MODE STREQUAL "write")
    foreach(ext hpp json)
      execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files
                        "${out}/${stem}.${ext}" "${SOURCE_DIR}/generated/${stem}.${ext}"
                      RESULT_VARIABLE differ)
      if(NOT differ EQUAL 0)
        list(APPEND stale "generated/${stem}.${ext}")
      endif()
    endforeach()
  endif()
endforeach()
if(stale)
  string(REPLACE ";" ", " stale "${stale}")
  message(FATAL_ERROR "stale: ${stale} differ from what the current engine emits; "
                      "run `cmake --build build --target regenerate` and commit generated/")
endif()
