# `cmake --install build [--prefix DIR]`: the eomgen program, the library with its
# public headers, and a CMake package (find_package(eomgen)) that provides
#   eomgen::eomgen   the library (include <eomgen/eomgen.hpp>, docs/library-api.md)
#   eomgen::cli      the program, which eomgen_generate() runs
#   eomgen_generate() (cmake/eomgen_generate.cmake)
# The templates of the generated files are embedded into the program and the
# library (cmake/embed_template.cmake): nothing else is needed at run time.
#
#   PREFIX/bin/eomgen
#   PREFIX/include/eomgen/*.hpp
#   PREFIX/lib/libeomgen_core.a
#   PREFIX/lib/cmake/eomgen/{eomgenConfig,eomgenConfigVersion,eomgenTargets*,eomgen_generate}.cmake
include(CMakePackageConfigHelpers)

set_target_properties(eomgen PROPERTIES EXPORT_NAME cli)
install(TARGETS eomgen eomgen_core EXPORT eomgenTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/eomgen DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(EOMGEN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/eomgen)
install(EXPORT eomgenTargets NAMESPACE eomgen:: DESTINATION ${EOMGEN_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/eomgenConfig.cmake.in
  ${PROJECT_BINARY_DIR}/eomgenConfig.cmake INSTALL_DESTINATION ${EOMGEN_CMAKE_DIR})
# 0.x: a minor version may break the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/eomgenConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/eomgenConfig.cmake ${PROJECT_BINARY_DIR}/eomgenConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/eomgen_generate.cmake
        DESTINATION ${EOMGEN_CMAKE_DIR})
