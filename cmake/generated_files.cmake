# generated/: the committed header and JSON of every shipped model (models/*.yaml).
#   cmake --build build --target regenerate   rewrites them with the current engine;
# the CTest test generated_files_up_to_date (tests/CMakeLists.txt) fails when a
# committed file differs from what the current engine emits.
add_custom_target(regenerate
  COMMAND ${CMAKE_COMMAND} -DEOMGEN=$<TARGET_FILE:eomgen> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DMODE=write -P ${PROJECT_SOURCE_DIR}/cmake/check_generated.cmake
  DEPENDS eomgen
  COMMENT "Regenerating generated/ from models/*.yaml"
  VERBATIM)
