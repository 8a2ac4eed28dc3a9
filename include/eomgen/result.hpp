// Deriving the equations of motion of a model file (docs/library-api.md).
//
//   eomgen::api::Result r = eomgen::api::derive("models/two_link_planar.yaml");
//   std::string header = eomgen::api::cpp_header(r);    // outputs.hpp
//
// The result is opaque: the symbolic expressions (GiNaC) stay inside the library,
// and this header needs nothing but the standard library.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "eomgen/options.hpp"

namespace eomgen::api {

/// Every failure of the API: a model file that cannot be read or is invalid
/// (what() is `FILE:LINE:COL: error: MESSAGE`, as the command line prints it, and
/// located() is true), an unknown parameter to bake, a derivation that fails.
/// (Running out of memory stays std::bad_alloc.)
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& what, bool located = false) : std::runtime_error(what), located_(located) {}
    /// Whether what() starts with the place in an input file that it is about.
    bool located() const { return located_; }

private:
    bool located_;
};

/// A model file read and checked, before any derivation (load()): its warnings can
/// be shown, and outputs checked, before the derivation's time is spent.
class LoadedModel {
public:
    const std::string& name() const;
    /// The model's warnings, `FILE:LINE:COL: warning: MESSAGE` each, in file order.
    std::vector<std::string> warnings() const;

    struct State;  // the library's own (src/api/state.hpp)
    explicit LoadedModel(std::shared_ptr<const State> state);
    const State& state() const { return *state_; }

private:
    std::shared_ptr<const State> state_;
};

/// One model and its equations of motion tau = M(q) qdd + H(q, qd) + G(q) + D(qd),
/// derived once; the emitters (outputs.hpp) format it. Copies share the derivation.
class Result {
public:
    /// The model's name (the generated namespace is eom::NAME) and title.
    const std::string& model_name() const;
    const std::string& title() const;
    /// The number of generalized coordinates (the size of q).
    int dof() const;
    /// The generalized coordinates' names in order (theta1, theta2, ...).
    std::vector<std::string> coordinates() const;
    /// The derivation's name: "lagrange" or "newton-euler".
    const std::string& method() const;
    /// The model's warnings, `FILE:LINE:COL: warning: MESSAGE` each, in file order.
    std::vector<std::string> warnings() const;
    /// False only when Method::Both found the two derivations to disagree.
    bool methods_agree() const;

    /// The library's own: the model and its derivation (src/api/state.hpp); a
    /// Result is made by derive().
    struct State;
    explicit Result(std::shared_ptr<const State> state);
    const State& state() const { return *state_; }

private:
    std::shared_ptr<const State> state_;
};

/// Loads `model_path` (YAML, docs/model-file.md; URDF by its .urdf extension, or
/// by its content) and checks it; options' model choices (URDF root and tip, inertia
/// checks, locks) apply. An empty path means the built-in lecture arm
/// (models/two_link_planar.yaml). Throws Error.
///
/// GiNaC is not thread-safe: call the API from one thread at a time. load and derive
/// set GiNaC::Digits to eomgen's working precision, as the program does.
LoadedModel load(const std::string& model_path, const Options& options = {});

/// Derives the equations of motion of `model` (and what options ask for besides:
/// the regressor, the linearization, the second method). Throws Error.
Result derive(const LoadedModel& model, const Options& options = {});

/// derive(load(model_path, options), options).
Result derive(const std::string& model_path, const Options& options = {});

/// The version of the library, e.g. "0.1.0".
const char* version();

}  // namespace eomgen::api
