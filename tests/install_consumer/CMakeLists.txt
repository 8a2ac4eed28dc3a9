# A project outside eomgen that uses an installed eomgen (tests/install_test.sh):
#   api_check   links eomgen::eomgen and derives MODEL through the API; its header
#               and JSON must be the bytes the installed program writes;
#   mass_check  compiles against the header eomgen_generate() makes from MODEL.
# cmake -S . -B BUILD -DCMAKE_PREFIX_PATH=PREFIX -DMODEL=two_link_planar.yaml -DEXPECTED_PREFIX=PREFIX
cmake_minimum_required(VERSION 3.18)
project(eomgen_install_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(eomgen 0.1 REQUIRED)

# eomgen_generate() must run the installed program, not one from a build tree.
get_target_property(program eomgen::cli LOCATION)
get_filename_component(program "${program}" REALPATH)
get_filename_component(expected "${EXPECTED_PREFIX}" REALPATH)
if(NOT program MATCHES "^${expected}/")
  message(FATAL_ERROR "eomgen::cli is ${program}, not under ${expected}")
endif()
message(STATUS "eomgen ${eomgen_VERSION}: ${program}")

eomgen_generate(two_link_eom "${MODEL}" HEADER two_link_planar.hpp)
add_executable(mass_check mass_check.cpp)
target_compile_options(mass_check PRIVATE -Wall -Wextra -Werror)
target_link_libraries(mass_check PRIVATE two_link_eom)

# What the program writes, for api_check to compare with: the header eomgen_generate()
# made, and the JSON of `eomgen derive MODEL --json FILE --quiet`.
set(reference_json "${CMAKE_CURRENT_BINARY_DIR}/reference.json")
add_custom_command(OUTPUT "${reference_json}"
  COMMAND eomgen::cli derive "${MODEL}" --json "${reference_json}" --quiet
  DEPENDS "${MODEL}" VERBATIM)
add_custom_target(reference_json DEPENDS "${reference_json}")
add_executable(api_check api_check.cpp)
target_link_libraries(api_check PRIVATE eomgen::eomgen)
add_dependencies(api_check reference_json two_link_eom_generate)
target_compile_definitions(api_check PRIVATE MODEL="${MODEL}"
  REFERENCE_HEADER="${CMAKE_CURRENT_BINARY_DIR}/eomgen_generated/two_link_eom/two_link_planar.hpp"
  REFERENCE_JSON="${reference_json}")
