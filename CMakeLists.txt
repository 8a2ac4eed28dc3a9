cmake_minimum_required(VERSION 3.18)
project(eomgen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EOMGEN_BUILD_TESTS "Build the test suite" ON)
option(EOMGEN_BUILD_BENCH "Build the benchmarks" ON)
# Off for users who build the package (a newer compiler's new warning must not stop
# their build); on in the project's own builds and CI (scripts/test.sh). The header
# checkers (tests/) compile the generated headers with -Werror either way.
option(EOMGEN_WERROR "Treat warnings in the project's own code (src/, tests/, bench/) as errors" OFF)

# Warnings of the project's own targets (third-party headers come in as SYSTEM
# includes: the imported GiNaC, Eigen and yaml-cpp targets, KDL in tests/).
set(EOMGEN_WARNING_FLAGS -Wall -Wextra -Wpedantic)
if(EOMGEN_WERROR)
  list(APPEND EOMGEN_WARNING_FLAGS -Werror)
endif()
option(EOMGEN_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only)" OFF)
option(EOMGEN_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(EOMGEN_BUILD_EXAMPLES "Build the examples (examples/)" ON)

include(GNUInstallDirs)

# The sanitizer build (tests/sanitize/, tests/fuzz/): one instrumented library for the
# sanitized tests and the fuzzers alike. With EOMGEN_FUZZ every unit also carries
# libFuzzer's coverage counters (-fsanitize=fuzzer-no-link); the fuzz targets add
# libFuzzer itself at their link.
if(EOMGEN_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "EOMGEN_FUZZ needs clang (libFuzzer): CC=clang-14 CXX=clang++-14 cmake ... -DEOMGEN_FUZZ=ON")
endif()
if(EOMGEN_SANITIZE OR EOMGEN_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(EOMGEN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac cln)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)  # URDF import (src/model/urdf_import.cpp)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 QUIET CONFIG)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

file(GLOB_RECURSE EOMGEN_CORE_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/model/*.cpp
  ${PROJECT_SOURCE_DIR}/src/kinematics/*.cpp
  ${PROJECT_SOURCE_DIR}/src/dynamics/*.cpp
  ${PROJECT_SOURCE_DIR}/src/simplification/*.cpp
  ${PROJECT_SOURCE_DIR}/src/planning/*.cpp
  ${PROJECT_SOURCE_DIR}/src/emitters/*.cpp
  ${PROJECT_SOURCE_DIR}/src/simulation/*.cpp
  ${PROJECT_SOURCE_DIR}/src/system/*.cpp
  ${PROJECT_SOURCE_DIR}/src/api/*.cpp)
# The engine and the public API (include/eomgen/, docs/library-api.md); installed and
# exported as eomgen::eomgen, whose users see include/ only.
add_library(eomgen_core STATIC ${EOMGEN_CORE_SOURCES})
add_library(eomgen::eomgen ALIAS eomgen_core)
set_target_properties(eomgen_core PROPERTIES EXPORT_NAME eomgen)
# The public API's headers (include/eomgen/) need only the standard library: its
# users get that include directory and nothing else; the libraries the engine is
# built on are link dependencies only (a static library's users link them too).
target_include_directories(eomgen_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(eomgen_core PRIVATE ${PROJECT_SOURCE_DIR}/src)
set(EOMGEN_ENGINE_DEFINITIONS EOMGEN_VERSION="${PROJECT_VERSION}" EOMGEN_TEMPLATE_DIR="${PROJECT_SOURCE_DIR}/templates")
# The symbolic Newton-Euler program, when its implementation is present.
if(EXISTS ${PROJECT_SOURCE_DIR}/src/dynamics/newton_euler.cpp)
  list(APPEND EOMGEN_ENGINE_DEFINITIONS EOMGEN_HAVE_NEWTON_EULER)
endif()
target_compile_definitions(eomgen_core PRIVATE ${EOMGEN_ENGINE_DEFINITIONS})
set(EOMGEN_ENGINE_LIBRARIES PkgConfig::GINAC PkgConfig::URDFDOM Eigen3::Eigen yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
target_link_libraries(eomgen_core PRIVATE ${EOMGEN_ENGINE_LIBRARIES})
target_compile_options(eomgen_core PRIVATE ${EOMGEN_WARNING_FLAGS})
# The engine's own headers (src/), for the code in this tree that uses them besides
# the API: the command line, the tests, the benchmarks and the fuzzers.
add_library(eomgen_engine INTERFACE)
target_include_directories(eomgen_engine INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(eomgen_engine INTERFACE ${EOMGEN_ENGINE_DEFINITIONS})
target_link_libraries(eomgen_engine INTERFACE eomgen_core ${EOMGEN_ENGINE_LIBRARIES})
# GiNaC's headers are about 90,000 lines, and nearly every source includes them
# (directly or through model/model.hpp): parsed once, into a precompiled header.
# CI's Release build (scripts/test.sh) compiles the library without it, so that a
# source that forgets an include still fails there.
option(EOMGEN_LIBRARY_PCH "Precompile GiNaC's and the standard library's headers for the library's sources" ON)
if(EOMGEN_LIBRARY_PCH)
  target_precompile_headers(eomgen_core PRIVATE <ginac/ginac.h> <string> <vector> <map> <set> <sstream> <algorithm>
                                                <functional> <optional> <stdexcept>)
endif()
# The simulator loads compiled model dynamics (src/simulation/compiled_dynamics.cpp).
target_link_libraries(eomgen_core PRIVATE ${CMAKE_DL_LIBS})
# The frames of the generated files, embedded into the binary (no files needed at run time).
set(EOMGEN_TEMPLATES ${PROJECT_SOURCE_DIR}/templates/cpp_header.hpp.in ${PROJECT_SOURCE_DIR}/templates/regressor.hpp.in
                     ${PROJECT_SOURCE_DIR}/templates/base_regressor.hpp.in
                     ${PROJECT_SOURCE_DIR}/templates/adaptive_regressor.hpp.in)
add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/generated_src/cpp_header_template.cpp
  COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/templates/cpp_header.hpp.in
          -DOUTPUT=${PROJECT_BINARY_DIR}/generated_src/cpp_header_template.cpp -DFUNCTION=cpp_header_template
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_template.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/templates/cpp_header.hpp.in ${PROJECT_SOURCE_DIR}/cmake/embed_template.cmake
  COMMENT "Embedding templates/cpp_header.hpp.in")
# The embedded templates as a library of their own, so that the fuzzers' engine
# (tests/fuzz/CMakeLists.txt) takes the same objects.
add_library(eomgen_templates OBJECT ${PROJECT_BINARY_DIR}/generated_src/cpp_header_template.cpp)
target_include_directories(eomgen_templates PRIVATE ${PROJECT_SOURCE_DIR}/src)
set_target_properties(eomgen_templates PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_sources(eomgen_core PRIVATE $<TARGET_OBJECTS:eomgen_templates>)

# The frames of the derivation documents (src/emitters/latex.cpp, html.cpp), embedded the same way.
function(eomgen_embed_template file function)
  add_custom_command(
    OUTPUT ${PROJECT_BINARY_DIR}/generated_src/${function}.cpp
    COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/templates/${file}
            -DOUTPUT=${PROJECT_BINARY_DIR}/generated_src/${function}.cpp -DFUNCTION=${function}
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_template.cmake
    DEPENDS ${PROJECT_SOURCE_DIR}/templates/${file} ${PROJECT_SOURCE_DIR}/cmake/embed_template.cmake
    COMMENT "Embedding templates/${file}")
  target_sources(eomgen_templates PRIVATE ${PROJECT_BINARY_DIR}/generated_src/${function}.cpp)
endfunction()
eomgen_embed_template(latex_document.tex latex_document_template)
eomgen_embed_template(html_document.html html_document_template)
eomgen_embed_template(regressor.hpp.in regressor_template)
eomgen_embed_template(base_regressor.hpp.in base_regressor_template)
eomgen_embed_template(adaptive_regressor.hpp.in adaptive_regressor_template)

file(GLOB EOMGEN_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(eomgen ${EOMGEN_CLI_SOURCES})
target_link_libraries(eomgen PRIVATE eomgen_engine)
if(TARGET CLI11::CLI11)
  target_link_libraries(eomgen PRIVATE CLI11::CLI11)
endif()
target_compile_options(eomgen PRIVATE ${EOMGEN_WARNING_FLAGS})

include(${PROJECT_SOURCE_DIR}/cmake/eomgen_generate.cmake)
include(${PROJECT_SOURCE_DIR}/cmake/generated_files.cmake)
include(${PROJECT_SOURCE_DIR}/cmake/install.cmake)

if(EOMGEN_BUILD_EXAMPLES)
  add_executable(derive_two_link ${PROJECT_SOURCE_DIR}/examples/derive_two_link.cpp)
  target_link_libraries(derive_two_link PRIVATE eomgen::eomgen)
  target_compile_options(derive_two_link PRIVATE ${EOMGEN_WARNING_FLAGS})
endif()

if(EOMGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EOMGEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(EOMGEN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
