find_package(GTest REQUIRED)
find_package(orocos_kdl REQUIRED)
include(GoogleTest)

# Shared test support: the independent numeric Newton–Euler, the KDL oracle and
# the random-chain generator.
file(GLOB EOMGEN_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(eomgen_test_support STATIC ${EOMGEN_TEST_SUPPORT})
target_include_directories(eomgen_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(eomgen_test_support SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS})
target_compile_options(eomgen_test_support PRIVATE ${EOMGEN_WARNING_FLAGS})
target_link_libraries(eomgen_test_support PUBLIC eomgen_engine ${orocos_kdl_LIBRARIES} GTest::gtest)
target_compile_definitions(eomgen_test_support PUBLIC
  EOMGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EOMGEN_BINARY="$<TARGET_FILE:eomgen>")

# One executable per tests/*_test.cpp, each test discovered by CTest. The tests'
# own units are compiled at -O1 (what they test, eomgen_core and the references in
# eomgen_test_support, at the build type's level) with one precompiled header of
# the libraries they all include: most of the suite's build time is compiling them.
file(GLOB EOMGEN_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
set(EOMGEN_TEST_PCH_FROM "")
set(EOMGEN_SLOW_TESTS cad_models_test target_emitters_test private_directory_test)
foreach(test_source ${EOMGEN_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE eomgen_test_support GTest::gtest_main)
  # (-O1 only where the build type optimises: in the sanitized Debug build it would
  # wake GCC 12's false -Wmaybe-uninitialized inside <regex>.)
  target_compile_options(${test_name} PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O1> ${EOMGEN_WARNING_FLAGS})
  if(EOMGEN_TEST_PCH_FROM STREQUAL "")
    target_precompile_headers(${test_name} PRIVATE <gtest/gtest.h> <ginac/ginac.h> <Eigen/Dense>)
    set(EOMGEN_TEST_PCH_FROM ${test_name})
  else()
    target_precompile_headers(${test_name} REUSE_FROM ${EOMGEN_TEST_PCH_FROM})
  endif()
  add_dependencies(${test_name} eomgen)
  # The runs of users' own robots must fail, not stall, when a derivation hangs; the
  # limits are several times a run on a loaded 2-core machine, so that no test
  # depends on the machine being idle.
  set(test_timeout 900)
  if(test_name STREQUAL "cad_models_test")
    set(test_timeout 1200)
  endif()
  # The fast tier (ctest -L unit): every test but the ones that derive whole CAD chains
  # or run the generated code in other languages.
  set(test_labels unit)
  if(test_name IN_LIST EOMGEN_SLOW_TESTS)
    set(test_labels slow)
  endif()
  gtest_discover_tests(${test_name} TEST_PREFIX "${test_name}." DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT ${test_timeout} LABELS ${test_labels})
endforeach()
# The HTML test decodes Chromium's screenshot (PNG) with zlib.
find_package(ZLIB REQUIRED)
target_link_libraries(html_test PRIVATE ZLIB::ZLIB)

# Generated C++. For every shipped model and 20 seeded random chains: generate the
# header twice at build time with eomgen_generate (runtime parameters, and every
# parameter baked; both with the regressor functions, --regressor), compile both with -Wall -Wextra -Wpedantic -Werror (-O1 keeps
# the build short) into the model's part of a checker (cpp_emitter_check_model.cpp),
# and run it as a CTest test against the numeric Newton–Euler and KDL. The checks
# themselves (cpp_emitter_check.cpp) are compiled once, for every model.
add_library(cpp_emitter_check_common OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/cpp_emitter_check.cpp)
target_include_directories(cpp_emitter_check_common PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(cpp_emitter_check_common PRIVATE -O1 ${EOMGEN_WARNING_FLAGS})
target_link_libraries(cpp_emitter_check_common PRIVATE eomgen_test_support GTest::gtest)
add_executable(random_chain_writer ${CMAKE_CURRENT_SOURCE_DIR}/tools/random_chain_writer.cpp
                                   ${CMAKE_CURRENT_SOURCE_DIR}/support/random_chain.cpp)
target_include_directories(random_chain_writer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(random_chain_writer PRIVATE Eigen3::Eigen)
target_compile_options(random_chain_writer PRIVATE ${EOMGEN_WARNING_FLAGS})

# The model's function templates in other scalar types (cpp_emitter_check_scalars.cpp),
# at -O0: the AutoDiffScalar instantiations of every function take minutes to optimise.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cpp_emitter_check_scalars.cpp PROPERTIES COMPILE_OPTIONS -O0)

# Extra arguments are eomgen options (the random chains skip the lecture-form
# simplification, which is slow for them and irrelevant to the generated code).
# The scalar types (float, Boost.Interval, AutoDiffScalar) are instantiated for the
# models of EOMGEN_SCALAR_CHECKS only: the instantiations are the same code paths on
# every model, and compiling them takes minutes per model (a tree, friction, the
# 7-joint arm, extra frames and a random chain cover
# them; PUMA 560's instantiations, 70 s of compiling, repeated the 7-joint arm's). The other checkers skip
# CppEmitterCheck.ScalarTemplatesAgreeWithDouble and check the derivatives against
# central differences alone.
set(EOMGEN_SCALAR_CHECKS two_link_planar three_link_planar gripper kuka_iiwa7 random_chain_1)
# The shipped models' checkers are compiled at -O2, as users build the headers (the
# optimiser's warnings, such as -Wmaybe-uninitialized; and on x86-64 the double
# overloads' AVX2 variant with the fused multiply-adds that GCC forms from -O2 on, so
# that it is what the checks compare with the references); the random and CAD chains' at -O0:
# GCC 12 takes minutes per chain at -O1 on their large straight-line functions (7 min
# for a 5-joint random chain's, 6 s at -O0), and what they check is the values.
set(EOMGEN_CHECK_OPTIMIZE -O2)
# The headers are generated with the regressor functions (--regressor --adaptive);
# EOMGEN_CHECK_REGRESSOR OFF around a model leaves them out.
set(EOMGEN_CHECK_REGRESSOR ON)
function(eomgen_cpp_check model)
  get_filename_component(stem "${model}" NAME_WE)
  set(regressor_option "")
  if(EOMGEN_CHECK_REGRESSOR)
    set(regressor_option --regressor --adaptive)
  endif()
  eomgen_generate(cpp_check_${stem}_runtime "${model}" NAMESPACE eom::check_runtime HEADER runtime.hpp
                  OPTIONS ${regressor_option} ${ARGN})
  eomgen_generate(cpp_check_${stem}_baked "${model}" BAKE all NAMESPACE eom::check_baked HEADER baked.hpp
                  OPTIONS ${regressor_option} ${ARGN})
  set(scalar_sources "")
  if(stem IN_LIST EOMGEN_SCALAR_CHECKS)
    set(scalar_sources ${CMAKE_CURRENT_SOURCE_DIR}/cpp_emitter_check_scalars.cpp)
  endif()
  add_executable(cpp_emitter_check_${stem} ${CMAKE_CURRENT_SOURCE_DIR}/cpp_emitter_check_model.cpp
                 ${scalar_sources} $<TARGET_OBJECTS:cpp_emitter_check_common>)
  if(stem IN_LIST EOMGEN_SCALAR_CHECKS)
    target_compile_definitions(cpp_emitter_check_${stem} PRIVATE EOMGEN_CHECK_SCALARS)
  endif()
  if(EOMGEN_CHECK_REGRESSOR)
    target_compile_definitions(cpp_emitter_check_${stem} PRIVATE EOMGEN_CHECK_REGRESSOR)
  endif()
  target_include_directories(cpp_emitter_check_${stem} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Always -Werror here: the generated header must compile without warnings; with
  # assertions (Eigen checks the sizes of AutoDiffScalar derivative vectors).
  target_compile_options(cpp_emitter_check_${stem} PRIVATE ${EOMGEN_CHECK_OPTIMIZE} -Wall -Wextra -Wpedantic -Werror -UNDEBUG)
  target_compile_definitions(cpp_emitter_check_${stem} PRIVATE EOM_MODEL_PATH="${model}")
  target_link_libraries(cpp_emitter_check_${stem} PRIVATE cpp_check_${stem}_runtime cpp_check_${stem}_baked
                        eomgen_test_support GTest::gtest_main)
  add_test(NAME cpp_emitter_check.${stem} COMMAND cpp_emitter_check_${stem})
  set_tests_properties(cpp_emitter_check.${stem} PROPERTIES TIMEOUT 900 LABELS unit)
endfunction()

# A model written at build time is written by one target that both generated
# headers wait for: with the Makefile generators, two targets depending on one
# custom command's output each run the command, and with -j2 one of them could read
# the file while the other was writing it ("the model file is empty").
function(eomgen_cpp_check_model_target yaml)
  get_filename_component(stem "${yaml}" NAME_WE)
  add_custom_target(cpp_check_${stem}_model DEPENDS ${yaml})
  add_dependencies(cpp_check_${stem}_runtime_generate cpp_check_${stem}_model)
  add_dependencies(cpp_check_${stem}_baked_generate cpp_check_${stem}_model)
endfunction()

# gripper: a tree with rotors and friction (smooth and sign); torso_two_arms: a tree;
# puma560 and the datasheets: DH and MDH, also against KDL's chain from the raw rows;
# three_link_planar and panda have extra frames (a tip, a flange).
foreach(model two_link_planar two_link_general cart_spring_pendulum three_link_planar scara puma560
              gripper torso_two_arms ur5 panda kuka_iiwa7)
  eomgen_cpp_check(${PROJECT_SOURCE_DIR}/models/${model}.yaml)
endforeach()
foreach(model dh4_datasheet mdh4_datasheet)
  eomgen_cpp_check(${CMAKE_CURRENT_SOURCE_DIR}/datasheet/${model}.yaml)
endforeach()
# Coupled joints in the generated C++ (joint_coupling_header_check.cpp): the coupled
# hand's header against the full hand's, reduced by the coupling.
eomgen_generate(coupling_coupled_header ${CMAKE_CURRENT_SOURCE_DIR}/coupling/coupled_hand.yaml
                NAMESPACE eom::coupled HEADER coupled.hpp)
eomgen_generate(coupling_full_header ${CMAKE_CURRENT_SOURCE_DIR}/coupling/full_hand.yaml
                NAMESPACE eom::full HEADER full.hpp)
add_executable(joint_coupling_header_check ${CMAKE_CURRENT_SOURCE_DIR}/joint_coupling_header_check.cpp)
target_include_directories(joint_coupling_header_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(joint_coupling_header_check PRIVATE -O1 -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(joint_coupling_header_check PRIVATE coupling_coupled_header coupling_full_header
                                                          GTest::gtest_main)
gtest_discover_tests(joint_coupling_header_check TEST_PREFIX "joint_coupling_header_check."
                     DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS unit)
# The header's detail::sincos (cpp_header_sincos_test.cpp), from one generated header.
target_link_libraries(cpp_header_sincos_test PRIVATE cpp_check_two_link_planar_runtime)
# The same tests of the portable code, one angle at a time (what processors without
# SSE2 run; EOMGEN_NO_SIMD selects it on any).
add_executable(cpp_header_sincos_portable_test ${CMAKE_CURRENT_SOURCE_DIR}/cpp_header_sincos_test.cpp)
target_compile_definitions(cpp_header_sincos_portable_test PRIVATE EOMGEN_NO_SIMD)
target_compile_options(cpp_header_sincos_portable_test PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O1> ${EOMGEN_WARNING_FLAGS})
target_link_libraries(cpp_header_sincos_portable_test PRIVATE eomgen_test_support GTest::gtest_main
                                                              cpp_check_two_link_planar_runtime)
gtest_discover_tests(cpp_header_sincos_portable_test TEST_PREFIX "cpp_header_sincos_portable_test."
                     DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS unit)
set(EOMGEN_CHECK_OPTIMIZE -O0)
foreach(seed RANGE 1 20)
  math(EXPR joints "1 + ${seed} % 5")  # 1 to 5 moving joints
  set(yaml ${CMAKE_CURRENT_BINARY_DIR}/random_chains/random_chain_${seed}.yaml)
  add_custom_command(OUTPUT ${yaml}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/random_chains
    COMMAND random_chain_writer ${seed} ${joints} ${yaml}
    DEPENDS random_chain_writer
    COMMENT "random chain ${seed} (${joints} joints)")
  eomgen_cpp_check(${yaml} --simplify never)
  eomgen_cpp_check_model_target(${yaml})
endforeach()

# Robots as CAD exports write them (6-8 significant digits, oblique axes, rpy,
# prismatic joints, fixed links): numeric inertias at 6 and 7 joints, symbolic
# inertial parameters at 6.
foreach(spec "1;6;cad" "2;7;cad" "3;6;cad-symbolic")
  list(GET spec 0 seed)
  list(GET spec 1 joints)
  list(GET spec 2 style)
  string(REPLACE "-" "_" stem "${style}_chain_${seed}_${joints}")
  set(yaml ${CMAKE_CURRENT_BINARY_DIR}/random_chains/${stem}.yaml)
  add_custom_command(OUTPUT ${yaml}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/random_chains
    COMMAND random_chain_writer ${seed} ${joints} ${yaml} ${style}
    DEPENDS random_chain_writer
    COMMENT "${style} chain ${seed} (${joints} joints)")
  eomgen_cpp_check(${yaml})
  eomgen_cpp_check_model_target(${yaml})
endforeach()

# generated/ is what the current engine emits (cmake --build build --target regenerate).
add_test(NAME generated_files_up_to_date
  COMMAND ${CMAKE_COMMAND} -DEOMGEN=$<TARGET_FILE:eomgen> -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DMODE=check
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/generated_check -P ${PROJECT_SOURCE_DIR}/cmake/check_generated.cmake)
set_tests_properties(generated_files_up_to_date PROPERTIES LABELS unit)

# Same input, same bytes: each output alone and all of them together in two orders,
# with address randomisation on and off and with a preloaded library.
set(determinism_models
  ${PROJECT_SOURCE_DIR}/models/two_link_planar.yaml
  ${PROJECT_SOURCE_DIR}/models/torso_two_arms.yaml
  ${PROJECT_SOURCE_DIR}/models/puma560.yaml
  ${PROJECT_SOURCE_DIR}/models/ur5.urdf
  ${CMAKE_CURRENT_BINARY_DIR}/random_chains/cad_chain_2_7.yaml
  ${CMAKE_CURRENT_BINARY_DIR}/random_chains/cad_symbolic_chain_3_6.yaml
  # Datasheet DH and MDH: twists typed as 1.5707963268, exact and floating-point terms mixed.
  ${CMAKE_CURRENT_SOURCE_DIR}/datasheet/dh4_datasheet.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/datasheet/mdh4_datasheet.yaml
  # Outputs of these once differed from run to run (the noise test's sums in GiNaC's
  # order, 1.0 or 1 in the documents; a power's base with GiNaC's sign; a CAD
  # coefficient exact in one run and floating in another).
  ${CMAKE_CURRENT_SOURCE_DIR}/determinism/cad_mdh7.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/determinism/cad_oblique3.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/determinism/cad_features5.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/determinism/cad_fixed_rotations6.yaml
  # The elbow arm's centres of mass lc - a: the Newton-Euler program once kept a
  # product with such a sum under the sign GiNaC gave the sum in that run.
  ${CMAKE_CURRENT_SOURCE_DIR}/textbook/elbow_arm.yaml)
# A signal that stops eomgen removes its temporaries and stops its helpers.
add_test(NAME cleanup_on_signal
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cleanup_on_signal_test.sh $<TARGET_FILE:eomgen>
          ${PROJECT_SOURCE_DIR}/models/two_link_general.yaml ${CMAKE_CURRENT_BINARY_DIR}/cleanup_on_signal)
set_tests_properties(cleanup_on_signal PROPERTIES TIMEOUT 300 LABELS slow)

# One test per model, so that CTest spreads them over the cores.
foreach(model ${determinism_models})
  get_filename_component(stem "${model}" NAME_WE)
  add_test(NAME determinism.${stem}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism_test.sh $<TARGET_FILE:eomgen>
            ${CMAKE_CURRENT_BINARY_DIR}/determinism ${model})
  # COST: CTest starts the longest first on a tree that has not run them yet (a fresh
  # clone), so that they do not finish alone at the end.
  set_tests_properties(determinism.${stem} PROPERTIES TIMEOUT 1800 LABELS slow COST 60)
endforeach()

# The installed package (cmake --install, find_package(eomgen), the library API and
# eomgen_generate() with the installed program) from a project of its own,
# tests/install_consumer. Needs only the eomgen target built;
# ctest -L install runs it alone.
add_test(NAME install_package
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_package)
set_tests_properties(install_package PROPERTIES TIMEOUT 600 LABELS install)

# The C, Python and MATLAB/Octave outputs, executed (target_emitters_test.cpp,
# code_text_test.cpp): the C++ header's compiler and Eigen, gcc for C99, Debian's
# python3 with NumPy (not a python3 earlier on PATH without it) and GNU Octave.
find_program(EOMGEN_TEST_CC_PROGRAM NAMES gcc cc REQUIRED)
find_program(EOMGEN_TEST_PYTHON_PROGRAM NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT EOMGEN_TEST_PYTHON_PROGRAM)
  find_program(EOMGEN_TEST_PYTHON_PROGRAM NAMES python3 REQUIRED)
endif()
find_program(EOMGEN_TEST_OCTAVE_PROGRAM NAMES octave-cli octave REQUIRED)
get_target_property(EOMGEN_TEST_EIGEN_DIRS Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET EOMGEN_TEST_EIGEN_DIRS 0 EOMGEN_TEST_EIGEN_DIR)
# code_text_test.cpp runs the same consumers on hostile text.
foreach(consumer_test target_emitters_test code_text_test)
  target_compile_definitions(${consumer_test} PRIVATE
    EOMGEN_TEST_CXX="${CMAKE_CXX_COMPILER}"
    EOMGEN_TEST_EIGEN="${EOMGEN_TEST_EIGEN_DIR}"
    EOMGEN_TEST_CC="${EOMGEN_TEST_CC_PROGRAM}"
    EOMGEN_TEST_PYTHON="${EOMGEN_TEST_PYTHON_PROGRAM}"
    EOMGEN_TEST_OCTAVE="${EOMGEN_TEST_OCTAVE_PROGRAM}")
endforeach()

# The layer rule of src/ (docs/design.md): each folder includes only the folders below it.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layer_rule COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layer_rule_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layer_rule PROPERTIES LABELS unit)
add_test(NAME house_rules COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/house_rules_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(house_rules PROPERTIES LABELS unit)
