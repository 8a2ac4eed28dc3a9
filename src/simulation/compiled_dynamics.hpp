// NumericDynamics from compiled code generated for the model.
//
// The generated header (emit_cpp) is wrapped in a small translation unit of
// extern "C" functions over double arrays (the parameters as an array in model
// order, copied into the generated Parameters struct), with D(q̇) and Q(q) for the
// power balance printed from the derivation (power_terms_code), compiled with the system
// compiler (`$CXX` or `c++`, -O2 -shared -fPIC, Eigen from pkg-config eigen3) into
// a shared library and loaded with dlopen. Libraries are cached: the file name is
// the FNV-1a 128-bit hash of the generated header, the wrapper, the compile command
// the eomgen version, the compiler (its path and `--version`) and the Eigen headers
// (path and version), so a changed model, generator, compiler or eomgen release
// never reuses a stale library. A library is built in a private directory and
// renamed into place (atomic: concurrent runs never see half a file), with the
// FNV-1a 128-bit hash of its bytes beside it (KEY.so.fnv1a128): a library that no
// longer matches its hash is rebuilt, not loaded. The cache directory must belong
// to the user with mode 0700 (created so; anything else is refused), below
// directories no one else can write to; it is opened once and used through its
// descriptor (system/private_directory.hpp), and a library is loaded from the
// bytes that were hashed, copied into an anonymous file. Without a cache (no
// XDG_CACHE_HOME or HOME), the library is built in a private temporary directory
// that is removed once it is loaded.
#pragma once

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dynamics/equations.hpp"
#include "model/model.hpp"
#include "simulation/numeric_dynamics.hpp"

namespace eomgen {

/// D(q̇) and Q(q) of NumericDynamics::dissipative_forces and load_forces as C++
/// expressions over the wrapper's double arrays qd, q and p (model parameter
/// order), one per coordinate ("0" where zero), and the functions they call.
struct PowerTermsCode {
    std::vector<std::string> dissipation, loads;
    std::set<std::string> functions;
};

/// From `d`, derived from `model`. Throws std::invalid_argument for a symbol that is
/// neither a velocity, a coordinate nor a parameter.
PowerTermsCode power_terms_code(const Model& model, const Dynamics& d);

/// FNV-1a, 128 bits (Fowler, Noll, Vo; IETF draft-eastlake-fnv), as 32 hexadecimal
/// digits: the cache's file names and the hash written beside each library. A
/// content hash against stale and damaged files, not a cryptographic one (the cache
/// is private).
std::string fnv1a_128(const std::string& data);

/// $XDG_CACHE_HOME/eomgen, else $HOME/.cache/eomgen, else "" (no cache).
std::string default_cache_dir();

/// The C++ compiler to use ($CXX when set, else c++ from PATH), or none.
std::optional<std::string> find_compiler();

struct CompiledDynamicsInfo {
    std::string library;      // the shared library loaded
    bool cache_hit = false;   // found in the cache (no compilation)
    bool cached = true;       // kept in a cache (false: built in a temporary directory, removed)
    double compile_seconds = 0;
};

class CompiledDynamics;

/// Loads (or builds into `cache_dir`, "" for none, and loads) the library for `header`, which
/// must declare namespace `header_namespace` with the generated functions; `parameters`
/// names the Parameters members in model order; `power_terms` (power_terms_code of the
/// same model) become its D and Q. Throws std::runtime_error with the reason (no
/// compiler, compiler errors with the log's path, dlopen failure).
std::unique_ptr<CompiledDynamics> load_compiled_dynamics(const std::string& header, const std::string& header_namespace,
                                                         int dof, const std::vector<std::string>& parameters,
                                                         const PowerTermsCode& power_terms,
                                                         const std::string& cache_dir);

class CompiledDynamics : public NumericDynamics {
public:
    ~CompiledDynamics() override;
    int dof() const override { return dof_; }
    int parameter_count() const override { return np_; }
    void inverse_dynamics(const double* q, const double* qd, const double* qdd, const double* p,
                          double* tau) const override {
        id_(q, qd, qdd, p, tau);
    }
    void forward_dynamics(const double* q, const double* qd, const double* tau, const double* p,
                          double* qdd) const override {
        fd_(q, qd, tau, p, qdd);
    }
    double kinetic_energy(const double* q, const double* qd, const double* p) const override { return T_(q, qd, p); }
    double potential_energy(const double* q, const double* p) const override { return V_(q, p); }
    void dissipative_forces(const double* qd, const double* p, double* D) const override { D_(qd, p, D); }
    void load_forces(const double* q, const double* p, double* Q) const override { Q_(q, p, Q); }
    bool has_dissipation() const override { return has_dissipation_; }
    bool has_loads() const override { return has_loads_; }
    std::string description() const override;
    const CompiledDynamicsInfo& info() const { return info_; }

private:
    friend std::unique_ptr<CompiledDynamics> load_compiled_dynamics(const std::string&, const std::string&, int,
                                                                    const std::vector<std::string>&,
                                                                    const PowerTermsCode&, const std::string&);
    CompiledDynamics() = default;
    /// The model's functions in the library loaded as `handle` (whose bytes `memfd`
    /// holds), checked against the ABI, `dof` and the parameter count; nullptr (the
    /// handle closed) when it is not a library of this model.
    static std::unique_ptr<CompiledDynamics> bind(void* handle, int memfd, int dof, size_t parameter_count);
    using Id = void (*)(const double*, const double*, const double*, const double*, double*);
    using Energy2 = double (*)(const double*, const double*, const double*);
    using Energy1 = double (*)(const double*, const double*);
    using Force = void (*)(const double*, const double*, double*);
    void* handle_ = nullptr;
    int memfd_ = -1;  // the library's bytes, while loaded
    int dof_ = 0, np_ = 0;
    Id id_ = nullptr, fd_ = nullptr;
    Energy2 T_ = nullptr;
    Energy1 V_ = nullptr;
    Force D_ = nullptr, Q_ = nullptr;
    bool has_dissipation_ = false, has_loads_ = false;
    CompiledDynamicsInfo info_;
};

}  // namespace eomgen
