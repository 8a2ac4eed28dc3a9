// Estimating a model's base inertial parameters from measured motion: what `eomgen
// identify MODEL DATA` does (docs/identification.md, docs/library-api.md).
#pragma once

#include <string>
#include <vector>

#include "eomgen/result.hpp"

namespace eomgen::api {

struct IdentifyOptions {
    /// "W1,W2,...": one weight per joint, multiplying that joint's equations
    /// (`--weights`; the values are expressions in the model's parameters). Empty:
    /// all 1.
    std::string weights;
    /// Two passes, the second weighting each joint by the inverse RMS of its first
    /// residual (`--reweight`; not with `weights`).
    bool reweight = false;
    /// "NAME=VALUE,...": values of the model's parameters the regressor uses (`--set`).
    std::string set;
};

struct IdentifyReport {
    /// False when the data leave some base parameters undetermined; `text` then says
    /// which (the program prints it on stderr and exits with status 1).
    bool identified = false;
    /// What the program prints: one line per base parameter, the condition numbers,
    /// the residuals.
    std::string text;
    /// The estimate as JSON (`--json`); empty when not identified.
    std::string json;
    /// Per base parameter: its expression in the standard parameters, the estimate
    /// and its standard deviation (empty when not identified).
    std::vector<std::string> base_parameters;
    std::vector<double> estimate, standard_deviation;
    double condition_number = 0;
    double residual_rms = 0;
    int samples = 0;
};

/// Reads the measurements `data_path` (a CSV as `eomgen simulate --out` writes it:
/// per joint NAME, NAME_dot, NAME_ddot and tau_NAME) and estimates `model`'s base
/// parameters by least squares. Throws Error (a located one for a bad data file).
IdentifyReport identify(const LoadedModel& model, const std::string& data_path, const IdentifyOptions& options = {});

}  // namespace eomgen::api
