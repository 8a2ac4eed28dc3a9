# bench: generated inverse_dynamics, mass_matrix, gravity and forward_dynamics for
# PUMA 560 and the KUKA LBR iiwa 7 (geometry and gravity baked, inertial parameters
# at runtime: --bake non-inertial) against KDL's ChainIdSolver_RNE and ChainDynParam
# on the same model, in one process (dynamics_bench.cpp). callgrind_driver runs one
# function N times, for instruction counts:
#   valgrind --tool=callgrind bench/callgrind_driver puma560 tau 1000
find_package(benchmark QUIET)
if(NOT benchmark_FOUND OR NOT TARGET eomgen_test_support)
  message(STATUS "bench: needs Google Benchmark and the test support library; skipped")
  return()
endif()
eomgen_generate(bench_puma560 ${PROJECT_SOURCE_DIR}/models/puma560.yaml BAKE non-inertial)
eomgen_generate(bench_kuka_iiwa7 ${PROJECT_SOURCE_DIR}/models/kuka_iiwa7.yaml BAKE non-inertial)
add_executable(bench ${CMAKE_CURRENT_SOURCE_DIR}/dynamics_bench.cpp ${CMAKE_CURRENT_SOURCE_DIR}/derivation_bench.cpp)
target_compile_options(bench PRIVATE -O2 -Wall -Wextra -Wpedantic)
target_compile_definitions(bench PRIVATE EOMGEN_MODELS="${PROJECT_SOURCE_DIR}/models")
target_link_libraries(bench PRIVATE bench_puma560 bench_kuka_iiwa7 eomgen_test_support benchmark::benchmark)
add_executable(callgrind_driver ${CMAKE_CURRENT_SOURCE_DIR}/callgrind_driver.cpp)
target_compile_options(callgrind_driver PRIVATE -O2)
target_compile_definitions(callgrind_driver PRIVATE EOMGEN_MODELS="${PROJECT_SOURCE_DIR}/models")
target_link_libraries(callgrind_driver PRIVATE bench_puma560 bench_kuka_iiwa7 eomgen_test_support)
