# bench: generated inverse_dynamics, mass_matrix, gravity and forward_dynamics for
# PUMA 560 and the KUKA LBR iiwa 7 (geometry and gravity baked, inertial parameters
# at runtime: --bake non-inertial) against KDL's ChainIdSolver_RNE and ChainDynParam,
# and every link's Jacobian (frame_jacobians) against KDL's ChainJntToJacSolver, on the
# same model, in one process (dynamics_bench.cpp). callgrind_driver runs one function
# N times, for instruction counts:
#   valgrind --tool=callgrind bench/callgrind_driver puma560 tau 1000
#   valgrind --tool=callgrind bench/callgrind_driver kuka_iiwa7 J_all 1000
# (callgrind_driver_sse2: the same with EOMGEN_NO_DISPATCH, the header's SSE2 code alone;
# callgrind_driver_v3: compiled with -march=x86-64-v3.)
# bench_scaling: derivation time and peak memory against the number of joints (random CAD
# chains, numeric and symbolic, and planar n-link arms; derive_scaling.sh), with the growth
# exponents and an operation count against a numeric Newton-Euler. About 12 minutes;
# not part of all or of ctest: cmake --build build --target bench_scaling
# (script options, e.g. --quick, through -DEOMGEN_BENCH_SCALING_ARGS=--quick).
set(EOMGEN_BENCH_SCALING_ARGS "" CACHE STRING "Options for bench/derive_scaling.sh (target bench_scaling)")
if(TARGET random_chain_writer)
  separate_arguments(bench_scaling_args UNIX_COMMAND "${EOMGEN_BENCH_SCALING_ARGS}")
  add_custom_target(bench_scaling
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/derive_scaling.sh ${bench_scaling_args}
            $<TARGET_FILE:eomgen> $<TARGET_FILE:random_chain_writer>
    USES_TERMINAL
    VERBATIM
    COMMENT "Derivation scaling (bench/derive_scaling.sh)")
  add_dependencies(bench_scaling eomgen random_chain_writer)
else()
  message(STATUS "bench: bench_scaling needs random_chain_writer (EOMGEN_BUILD_TESTS); skipped")
endif()
find_package(benchmark QUIET)
if(NOT benchmark_FOUND OR NOT TARGET eomgen_test_support)
  message(STATUS "bench: needs Google Benchmark and the test support library; skipped")
  return()
endif()
eomgen_generate(bench_puma560 ${PROJECT_SOURCE_DIR}/models/puma560.yaml BAKE non-inertial OPTIONS --regressor)
eomgen_generate(bench_kuka_iiwa7 ${PROJECT_SOURCE_DIR}/models/kuka_iiwa7.yaml BAKE non-inertial OPTIONS --regressor)
add_executable(bench ${CMAKE_CURRENT_SOURCE_DIR}/dynamics_bench.cpp ${CMAKE_CURRENT_SOURCE_DIR}/derivation_bench.cpp)
target_compile_options(bench PRIVATE -O2 ${EOMGEN_WARNING_FLAGS})
target_compile_definitions(bench PRIVATE EOMGEN_MODELS="${PROJECT_SOURCE_DIR}/models")
target_link_libraries(bench PRIVATE bench_puma560 bench_kuka_iiwa7 eomgen_test_support benchmark::benchmark)
add_executable(callgrind_driver ${CMAKE_CURRENT_SOURCE_DIR}/callgrind_driver.cpp)
target_compile_options(callgrind_driver PRIVATE -O2 ${EOMGEN_WARNING_FLAGS})
target_compile_definitions(callgrind_driver PRIVATE EOMGEN_MODELS="${PROJECT_SOURCE_DIR}/models")
target_link_libraries(callgrind_driver PRIVATE bench_puma560 bench_kuka_iiwa7 eomgen_test_support)
# The two variants below compile the same driver again at -O2 with other flags; CI
# (scripts/test.sh) leaves them out: the driver itself and the generated headers'
# -O2 compile are checked by callgrind_driver and the header checkers (tests/).
option(EOMGEN_BENCH_VARIANTS "Build callgrind_driver_sse2 and callgrind_driver_v3" ON)
if(NOT EOMGEN_BENCH_VARIANTS)
  return()
endif()
# The same driver with the header's SSE2 code alone (EOMGEN_NO_DISPATCH): what the
# double functions run on an x86-64 processor without AVX2 and FMA, where
# callgrind_driver, compiled for generic x86-64 like it, runs their AVX2 and FMA
# variant on one that has them.
add_executable(callgrind_driver_sse2 ${CMAKE_CURRENT_SOURCE_DIR}/callgrind_driver.cpp)
target_compile_options(callgrind_driver_sse2 PRIVATE -O2 ${EOMGEN_WARNING_FLAGS})
target_compile_definitions(callgrind_driver_sse2 PRIVATE EOMGEN_MODELS="${PROJECT_SOURCE_DIR}/models" EOMGEN_NO_DISPATCH)
target_link_libraries(callgrind_driver_sse2 PRIVATE bench_puma560 bench_kuka_iiwa7 eomgen_test_support)
# The same driver with the generated code compiled for x86-64-v3 (AVX2 and FMA: three-
# operand instructions, no register copies, fused multiply-adds), the level of every
# x86-64 processor since about 2015; KDL stays the Debian library. It runs only where
# the processor has AVX2 (valgrind emulates it). Not built where the compiler lacks the flag.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=x86-64-v3 EOMGEN_HAVE_MARCH_X86_64_V3)
if(EOMGEN_HAVE_MARCH_X86_64_V3)
  add_executable(callgrind_driver_v3 ${CMAKE_CURRENT_SOURCE_DIR}/callgrind_driver.cpp)
  target_compile_options(callgrind_driver_v3 PRIVATE -O2 -march=x86-64-v3 ${EOMGEN_WARNING_FLAGS})
  target_compile_definitions(callgrind_driver_v3 PRIVATE EOMGEN_MODELS="${PROJECT_SOURCE_DIR}/models")
  target_link_libraries(callgrind_driver_v3 PRIVATE bench_puma560 bench_kuka_iiwa7 eomgen_test_support)
endif()
