# libFuzzer harnesses, built with -DEOMGEN_FUZZ=ON and clang; run them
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
  ${PROJECT_SOURCE_DIR}/src/simplification/cse.cpp
  ${PROJECT_SOURCE_DIR}/src/simplification/expansion_budget.cpp)
add_library(eomgen_fuzz_model STATIC ${EOMGEN_FUZZ_MODEL_SOURCES})
target_include_directories(eomgen_fuzz_model PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(eomgen_fuzz_model PUBLIC PkgConfig::GINAC PkgConfig::URDFDOM Eigen3::Eigen yaml-cpp fmt::fmt
                      nlohmann_json::nlohmann_json)
target_compile_options(eomgen_fuzz_model PUBLIC ${EOMGEN_FUZZ_LIB_FLAGS})

# (and the two sources the data reader and the text of generated code need)
target_sources(eomgen_fuzz_model PRIVATE ${PROJECT_SOURCE_DIR}/src/dynamics/measurements.cpp
                                         ${PROJECT_SOURCE_DIR}/src/emitters/code_text.cpp)

foreach(target model_parser_fuzz expression_fuzz urdf_import_fuzz measurements_fuzz code_text_fuzz)
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp)
  target_link_libraries(${target} PRIVATE eomgen_fuzz_model)
  target_compile_options(${target} PRIVATE ${EOMGEN_FUZZ_FLAGS})
  target_link_options(${target} PRIVATE ${EOMGEN_FUZZ_FLAGS})
endforeach()

# Past the parser: the derivation and every emitter, on the whole engine compiled
# again with the sanitizers (eomgen_fuzz_engine: every source but the command line).
file(GLOB_RECURSE EOMGEN_FUZZ_ENGINE_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/kinematics/*.cpp ${PROJECT_SOURCE_DIR}/src/dynamics/*.cpp
  ${PROJECT_SOURCE_DIR}/src/simplification/*.cpp ${PROJECT_SOURCE_DIR}/src/planning/*.cpp
  ${PROJECT_SOURCE_DIR}/src/emitters/*.cpp ${PROJECT_SOURCE_DIR}/src/simulation/*.cpp
  ${PROJECT_SOURCE_DIR}/src/system/*.cpp)
list(REMOVE_ITEM EOMGEN_FUZZ_ENGINE_SOURCES ${PROJECT_SOURCE_DIR}/src/simplification/inexact_numbers.cpp
     ${PROJECT_SOURCE_DIR}/src/simplification/canonical_order.cpp ${PROJECT_SOURCE_DIR}/src/simplification/cse.cpp
     ${PROJECT_SOURCE_DIR}/src/simplification/expansion_budget.cpp ${PROJECT_SOURCE_DIR}/src/dynamics/measurements.cpp ${PROJECT_SOURCE_DIR}/src/emitters/code_text.cpp)
add_library(eomgen_fuzz_engine STATIC ${EOMGEN_FUZZ_ENGINE_SOURCES} $<TARGET_OBJECTS:eomgen_templates>)
target_link_libraries(eomgen_fuzz_engine PUBLIC eomgen_fuzz_model)
target_compile_definitions(eomgen_fuzz_engine PUBLIC $<TARGET_PROPERTY:eomgen_core,COMPILE_DEFINITIONS>)
target_include_directories(eomgen_fuzz_engine PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/include)
target_compile_options(eomgen_fuzz_engine PRIVATE ${EOMGEN_FUZZ_LIB_FLAGS})
add_executable(derive_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/derive_fuzz.cpp)
target_link_libraries(derive_fuzz PRIVATE eomgen_fuzz_engine eomgen_fuzz_model)
target_compile_options(derive_fuzz PRIVATE ${EOMGEN_FUZZ_FLAGS})
target_link_options(derive_fuzz PRIVATE ${EOMGEN_FUZZ_FLAGS})

add_custom_target(fuzzers DEPENDS model_parser_fuzz expression_fuzz urdf_import_fuzz measurements_fuzz code_text_fuzz
                                  derive_fuzz)
