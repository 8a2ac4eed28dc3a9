find_package(GTest REQUIRED)
find_package(orocos_kdl REQUIRED)
include(GoogleTest)

# Shared test support: the independent numeric Newton–Euler, the KDL oracle and
# the random-chain generator.
file(GLOB EOMGEN_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(eomgen_test_support STATIC ${EOMGEN_TEST_SUPPORT})
target_include_directories(eomgen_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(eomgen_test_support PUBLIC eomgen_core ${orocos_kdl_LIBRARIES} GTest::gtest)
target_compile_definitions(eomgen_test_support PUBLIC
  EOMGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EOMGEN_BINARY="$<TARGET_FILE:eomgen>")

# One executable per tests/*_test.cpp, each test discovered by CTest.
file(GLOB EOMGEN_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(test_source ${EOMGEN_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE eomgen_test_support GTest::gtest_main)
  add_dependencies(${test_name} eomgen)
  gtest_discover_tests(${test_name} TEST_PREFIX "${test_name}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach()
