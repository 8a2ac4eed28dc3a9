// eomgen as a library: derive the equations of motion of a robot model and emit
// them as C++, JSON, LaTeX or a summary (docs/library-api.md).
//
//   #include <eomgen/eomgen.hpp>
//
//   eomgen::api::Options options;
//   options.method = eomgen::api::Method::NewtonEuler;
//   const eomgen::api::Result r = eomgen::api::derive("two_link_planar.yaml", options);
//   std::string header = eomgen::api::cpp_header(r);
//
// CMake: find_package(eomgen REQUIRED) and target_link_libraries(app PRIVATE eomgen::eomgen).
#pragma once

#include "eomgen/check.hpp"
#include "eomgen/identify.hpp"
#include "eomgen/options.hpp"
#include "eomgen/outputs.hpp"
#include "eomgen/result.hpp"
#include "eomgen/simulate.hpp"
