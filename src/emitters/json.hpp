// The JSON result of contract §3.
#pragma once

#include <string>

#include "dynamics/equations.hpp"
#include "model/model.hpp"

namespace eomgen {

struct JsonOptions {
    /// Share subexpressions ("subexpressions" key) even for simplified results.
    bool force_subexpressions = false;
};

std::string emit_json(const Model& model, const Dynamics& d, const JsonOptions& options = {});

/// A prefix for temporaries that no parameter or coordinate name starts with.
std::string temporary_prefix(const Model& model, const std::string& wanted);

}  // namespace eomgen
