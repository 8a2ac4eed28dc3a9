# libFuzzer harnesses, built with -DEOMGEN_FUZZ=ON and clang (the top-level
# CMakeLists.txt then compiles every unit with ASan, UBSan and libFuzzer's coverage
# counters); run them with tests/fuzz/run_fuzzers.sh. Each links the instrumented
# engine, eomgen_core (through eomgen_engine): the same objects the sanitized tests (tests/sanitize/) run.
set(EOMGEN_FUZZ_FLAGS -fsanitize=fuzzer)
set(EOMGEN_FUZZ_TARGETS model_parser_fuzz expression_fuzz urdf_import_fuzz measurements_fuzz code_text_fuzz
                        derive_fuzz)
foreach(target ${EOMGEN_FUZZ_TARGETS})
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp)
  target_link_libraries(${target} PRIVATE eomgen_engine)
  target_compile_options(${target} PRIVATE ${EOMGEN_FUZZ_FLAGS})
  target_link_options(${target} PRIVATE ${EOMGEN_FUZZ_FLAGS})
endforeach()
add_custom_target(fuzzers DEPENDS ${EOMGEN_FUZZ_TARGETS})
