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

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac cln)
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
  ${PROJECT_SOURCE_DIR}/src/emitters/*.cpp)
add_library(eomgen_core STATIC ${EOMGEN_CORE_SOURCES})
target_include_directories(eomgen_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(eomgen_core PUBLIC
  EOMGEN_VERSION="${PROJECT_VERSION}"
  EOMGEN_TEMPLATE_DIR="${PROJECT_SOURCE_DIR}/templates")
target_link_libraries(eomgen_core PUBLIC PkgConfig::GINAC Eigen3::Eigen yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(eomgen_core PRIVATE -Wall -Wextra)

file(GLOB EOMGEN_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(eomgen ${EOMGEN_CLI_SOURCES})
target_link_libraries(eomgen PRIVATE eomgen_core)
if(TARGET CLI11::CLI11)
  target_link_libraries(eomgen PRIVATE CLI11::CLI11)
endif()
target_compile_options(eomgen PRIVATE -Wall -Wextra)

if(EOMGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EOMGEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
