// derive_cpp_inputs: the derivations the C++ emitter chooses from.
#include <filesystem>

#include "dynamics/lagrange.hpp"
#include "emitters/cpp_emitter.hpp"
#include "model/bake.hpp"
#ifdef EOMGEN_HAVE_NEWTON_EULER
#include "dynamics/newton_euler.hpp"
#endif
#include "dynamics/composite_rigid_body.hpp"

namespace eomgen {

CppInputs derive_cpp_inputs(const Model& model, const std::vector<std::string>& bake, const Dynamics* unbaked_lagrange,
                            const std::string& namespace_name) {
    CppInputs in;
    in.baked = bake;
    in.model = bake_parameters(model, bake);
    // The baked model is derived as the unbaked one was (simplified or not).
    DeriveOptions options;
    if (unbaked_lagrange && !unbaked_lagrange->simplified) options.simplify = SimplifyMode::Never;
    in.lagrange = (bake.empty() && unbaked_lagrange) ? *unbaked_lagrange : derive_lagrange(in.model, options);
#ifdef EOMGEN_HAVE_NEWTON_EULER
    NewtonEulerOptions with;
    with.with_gravity = true;
    in.newton_euler_tau = newton_euler_tau_program(in.model, with);
    NewtonEulerOptions without;
    without.with_gravity = false;
    in.newton_euler_tau_without_gravity = newton_euler_tau_program(in.model, without);
#endif
    in.composite_rigid_body_mass_matrix = composite_rigid_body_mass_matrix(in.model);
    in.model_file = model.source.empty() ? "<built-in>" : std::filesystem::path(model.source).filename().string();
    in.namespace_name = namespace_name.empty() ? "eom::" + model.name : namespace_name;
    return in;
}

}  // namespace eomgen
