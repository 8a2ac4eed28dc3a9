# eomgen_generate(TARGET MODEL [BAKE names] [NAMESPACE ns] [HEADER file.hpp] [OPTIONS eomgen options...])
#
# Runs `eomgen derive MODEL --cpp HEADER` at build time and yields an INTERFACE
# library TARGET whose include directory holds the generated header (default name:
# the model file's stem, e.g. puma560.hpp). The header is regenerated when the
# model, the templates or eomgen itself change. BAKE is passed to --bake (a
# comma-separated list of parameter names, `all` or `non-inertial`), NAMESPACE to
# --namespace (default eom::<model name>); OPTIONS are passed to `eomgen derive` as they are.
#
#   include(eomgen_generate)
#   eomgen_generate(puma_eom models/puma560.yaml BAKE non-inertial)
#   target_link_libraries(controller PRIVATE puma_eom)   # #include "puma560.hpp"
#
# Outside this project: after find_package(eomgen) it runs the installed program
# (the imported target eomgen::cli); otherwise, or to run another program, set
# EOMGEN_EXECUTABLE to it (else it is looked for on the PATH).
function(eomgen_generate target model)
  cmake_parse_arguments(ARG "" "BAKE;NAMESPACE;HEADER" "OPTIONS" ${ARGN})
  get_filename_component(model_path "${model}" ABSOLUTE)
  get_filename_component(stem "${model}" NAME_WE)
  if(NOT ARG_HEADER)
    set(ARG_HEADER "${stem}.hpp")
  endif()
  if(TARGET eomgen)
    set(program $<TARGET_FILE:eomgen>)
    set(program_dependency eomgen)
  elseif(NOT EOMGEN_EXECUTABLE AND TARGET eomgen::cli)
    set(program $<TARGET_FILE:eomgen::cli>)
    set(program_dependency $<TARGET_FILE:eomgen::cli>)
  else()
    if(NOT EOMGEN_EXECUTABLE)
      find_program(EOMGEN_EXECUTABLE eomgen REQUIRED)
    endif()
    set(program ${EOMGEN_EXECUTABLE})
    set(program_dependency ${EOMGEN_EXECUTABLE})
  endif()
  set(dir "${CMAKE_CURRENT_BINARY_DIR}/eomgen_generated/${target}")
  set(header "${dir}/${ARG_HEADER}")
  set(options)
  if(ARG_BAKE)
    list(APPEND options --bake "${ARG_BAKE}")
  endif()
  if(ARG_NAMESPACE)
    list(APPEND options --namespace "${ARG_NAMESPACE}")
  endif()
  list(APPEND options ${ARG_OPTIONS})
  add_custom_command(
    OUTPUT "${header}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${dir}"
    COMMAND ${program} derive "${model_path}" --cpp "${header}" ${options} --quiet
    DEPENDS "${model_path}" ${program_dependency} ${EOMGEN_TEMPLATES}
    COMMENT "eomgen: ${ARG_HEADER} from ${model}"
    VERBATIM)
  add_custom_target(${target}_generate DEPENDS "${header}")
  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_generate)
  target_include_directories(${target} INTERFACE "${dir}")
  if(TARGET Eigen3::Eigen)
    target_link_libraries(${target} INTERFACE Eigen3::Eigen)
  endif()
endfunction()
