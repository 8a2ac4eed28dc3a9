// The values of eomgen simulate's options (--from, --to, --via, --via-times, --qd0,
// --gains, --set, --mismatch): expressions of numbers, pi, the functions of the
// model file's values (docs/model-file.md) and the model's parameters at their
// values for the run, in comma-separated lists (one value per joint) and
// semicolon-separated lists of points (via points).
//
// Every error is a std::invalid_argument whose message starts with the option,
// e.g. "--to: expected 2 comma-separated values (theta1, theta2), got 1".
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <utility>
#include <vector>

#include "model/model.hpp"

namespace eomgen {

class ValueParser {
public:
    /// `values`: one per model parameter, in Model::parameters order.
    ValueParser(const Model& model, const std::vector<double>& values);

    /// One value ("--to: empty value", "--to: 'TEXT': WHY" for an expression that
    /// does not parse or is not a finite number).
    double value(const std::string& option, const std::string& text) const;
    /// Comma-separated values, any number of them.
    std::vector<double> list(const std::string& option, const std::string& text) const;
    /// Comma-separated values, one per coordinate of `model` (with `actuated_only`:
    /// one per actuated coordinate, those without `actuated: false`, in order).
    std::vector<double> joints(const std::string& option, const std::string& text, const Model& model,
                               bool actuated_only = false) const;
    /// Semicolon-separated points, each as `joints`.
    std::vector<std::vector<double>> points(const std::string& option, const std::string& text, const Model& model,
                                            bool actuated_only = false) const;

private:
    GiNaC::symtab table_;
    GiNaC::exmap values_;
};

/// NAME=VALUE,... with NAME a parameter of `model`: (parameter index, value text)
/// pairs in the order given; `value_name` is what the message calls VALUE.
std::vector<std::pair<size_t, std::string>> parameter_assignments(const std::string& option,
                                                                  const std::string& text, const Model& model,
                                                                  const char* value_name = "VALUE");

/// The parameter values of a run: the model's defaults, then `set` (--set
/// NAME=VALUE,..., evaluated at the defaults). A parameter left without a value is
/// an error naming it.
std::vector<double> run_parameter_values(const Model& model, const std::string& set);

/// The simulated plant's parameters: `values` with the factors of `mismatch`
/// (--mismatch NAME=FACTOR,..., evaluated at `values`) applied.
std::vector<double> plant_parameter_values(const Model& model, const std::vector<double>& values,
                                           const std::string& mismatch);

}  // namespace eomgen
