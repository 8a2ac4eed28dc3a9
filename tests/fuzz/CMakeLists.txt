# libFuzzer harnesses (issue 15), built with -DEOMGEN_FUZZ=ON and clang; run them
# with tests/fuzz/run_fuzzers.sh. They link eomgen_fuzz_model, the model sources
# (and the few simplification sources they use) compiled again with the sanitizers;
# eomgen_core is left as it is.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "EOMGEN_FUZZ needs clang (libFuzzer): CC=clang-14 CXX=clang++-14 cmake ... -DEOMGEN_FUZZ=ON")
endif()

set(EOMGEN_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
set(EOMGEN_FUZZ_LIB_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                          -fno-sanitize-recover=undefined)

file(GLOB EOMGEN_FUZZ_MODEL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/model/*.cpp)
list(APPEND EOMGEN_FUZZ_MODEL_SOURCES
  ${PROJECT_SOURCE_DIR}/src/simplification/inexact_numbers.cpp
  ${PROJECT_SOURCE_DIR}/src/simplification/canonical_order.cpp
  ${PROJECT_SOURCE_DIR}/src/simplification/cse.cpp)
add_library(eomgen_fuzz_model STATIC ${EOMGEN_FUZZ_MODEL_SOURCES})
target_include_directories(eomgen_fuzz_model PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(eomgen_fuzz_model PUBLIC PkgConfig::GINAC PkgConfig::URDFDOM Eigen3::Eigen yaml-cpp fmt::fmt
                      nlohmann_json::nlohmann_json)
target_compile_options(eomgen_fuzz_model PUBLIC ${EOMGEN_FUZZ_LIB_FLAGS})

foreach(target model_parser_fuzz expression_fuzz urdf_import_fuzz)
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp)
  target_link_libraries(${target} PRIVATE eomgen_fuzz_model)
  target_compile_options(${target} PRIVATE ${EOMGEN_FUZZ_FLAGS})
  target_link_options(${target} PRIVATE ${EOMGEN_FUZZ_FLAGS})
endforeach()
add_custom_target(fuzzers DEPENDS model_parser_fuzz expression_fuzz urdf_import_fuzz)
