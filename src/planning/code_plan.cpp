#include "planning/code_plan.hpp"

#include <filesystem>
#include <functional>
#include <algorithm>
#include <set>

#include "dynamics/christoffel.hpp"
#include "dynamics/composite_rigid_body.hpp"
#include "dynamics/lagrange.hpp"
#include "model/bake.hpp"
#include "model/cpp_names.hpp"
#include "simplification/common_operands.hpp"
#include "simplification/paired_derivative.hpp"
#include "simplification/program_derivative.hpp"
#include "simplification/vertex_elimination.hpp"
#include "simplification/program_transforms.hpp"
#ifdef EOMGEN_HAVE_NEWTON_EULER
#include "dynamics/newton_euler.hpp"
#endif

namespace eomgen {

using GiNaC::ex;

std::vector<const FunctionPlan*> CodePlan::functions() const {
    return {&mass_matrix,      &bias,           &gravity,          &coriolis,
            &inverse_dynamics, &forward_dynamics, &kinetic_energy, &potential_energy,
            &inverse_dynamics_derivatives};
}

namespace {

const char* const kClosedForm = "Lagrange closed form";

constexpr auto kNoPattern = GiNaC::subs_options::no_pattern | GiNaC::subs_options::pattern_is_not_product;

// Names for the arguments of the shared M: fn_NAME for a call of one symbol
// (sin_q2), fn_K otherwise; never a coordinate's or parameter's name, never twice.
class ArgumentNames {
public:
    explicit ArgumentNames(const Model& m) {
        for (int i = 0; i < m.dof(); ++i) taken_.insert(m.coordinate(i).name);
        for (const auto& p : m.parameters) taken_.insert(p.name);
    }
    GiNaC::symbol operator()(const ex& call) {
        const std::string fn = GiNaC::ex_to<GiNaC::function>(call).get_name();
        return fresh(GiNaC::is_a<GiNaC::symbol>(call.op(0))
                         ? fn + "_" + GiNaC::ex_to<GiNaC::symbol>(call.op(0)).get_name()
                         : fn + "_" + std::to_string(counter_++));
    }
    // `wanted`, or with underscores appended until it is new.
    GiNaC::symbol fresh(std::string wanted) {
        while (taken_.count(wanted)) wanted += "_";
        taken_.insert(wanted);
        return GiNaC::symbol(wanted);
    }

private:
    std::set<std::string> taken_;
    long counter_ = 0;
};

// A prepared program split into its calls of inputs only (sin(q2), cos(q3 + 0.3):
// no temporary in their arguments) and the rest, which reads them as symbols.
struct SplitProgram {
    std::vector<GiNaC::symbol> arguments;  // the calls not in `known`
    std::vector<ex> calls;
    Program rest;
};

SplitProgram split_calls(const Program& p, ArgumentNames& names, const SharedMassMatrix* known = nullptr) {
    std::set<ex, GiNaC::ex_is_less> temps(p.temps.begin(), p.temps.end());
    std::function<bool(const ex&)> reads_temps = [&](const ex& e) {
        if (GiNaC::is_a<GiNaC::symbol>(e)) return temps.count(e) > 0;
        for (size_t i = 0; i < e.nops(); ++i)
            if (reads_temps(e.op(i))) return true;
        return false;
    };
    SplitProgram s;
    GiNaC::exmap map;
    for (size_t i = 0; i < p.temps.size(); ++i) {
        const ex& d = p.definitions[i];
        if (GiNaC::is_a<GiNaC::function>(d) && d.nops() == 1 && !reads_temps(d)) {
            bool found = false;
            if (known)
                for (size_t k = 0; k < known->calls.size() && !found; ++k)
                    if (known->calls[k].is_equal(d)) {
                        map[p.temps[i]] = known->arguments[k];
                        found = true;
                    }
            if (!found) {
                s.arguments.push_back(names(d));
                s.calls.push_back(d);
                map[p.temps[i]] = s.arguments.back();
            }
            continue;
        }
        s.rest.temps.push_back(p.temps[i]);
        s.rest.definitions.push_back(d.subs(map, kNoPattern));
    }
    s.rest.notes = p.notes;
    for (const auto& o : p.outputs) s.rest.outputs.push_back(o.subs(map, kNoPattern));
    return s;
}

// Arguments in the order of the coordinates they are calls of, sin before cos
// before other functions; calls of anything else after them, as they were.
void sort_by_coordinate(SplitProgram& s, const Model& m) {
    const auto q = m.q();
    const auto rank = [&](const ex& call) {
        const std::string fn = GiNaC::ex_to<GiNaC::function>(call).get_name();
        const int f = fn == "sin" ? 0 : fn == "cos" ? 1 : 2;
        for (size_t i = 0; i < q.size(); ++i)
            if (call.op(0).is_equal(q[i])) return std::make_pair(i, f);
        return std::make_pair(q.size(), 0);
    };
    std::vector<size_t> order(s.arguments.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return rank(s.calls[a]) < rank(s.calls[b]); });
    SplitProgram sorted;
    for (size_t i : order) {
        sorted.arguments.push_back(s.arguments[i]);
        sorted.calls.push_back(s.calls[i]);
    }
    s.arguments = std::move(sorted.arguments);
    s.calls = std::move(sorted.calls);
}

// ½ q̇ᵀ M q̇ = Σ_i q̇_i (M_ii (q̇_i/2) + Σ_{j<i} M_ij q̇_j), M by its lower triangle,
// the halves q̇_i/2 as temporaries (n(n+1)/2 + 2n multiplications).
Program quadratic_form(const std::vector<ex>& lower, const std::vector<GiNaC::symbol>& qd, ArgumentNames& names) {
    Program p;
    ex T = 0;
    size_t k = 0;
    for (size_t i = 0; i < qd.size(); ++i) {
        ex row = 0;
        for (size_t j = 0; j < i; ++j) row += lower[k++] * qd[j];
        if (!lower[k].is_zero()) {
            p.temps.push_back(names.fresh("half_" + qd[i].get_name()));
            p.definitions.push_back(qd[i] / 2);
            row += lower[k] * p.temps.back();
        }
        ++k;
        T += qd[i] * row;
    }
    p.outputs = {T};
    return p;
}

// Defines `arguments` = `calls` first, then the temporaries of `rest`.
Program with_calls(const std::vector<GiNaC::symbol>& arguments, const std::vector<ex>& calls, const Program& rest) {
    Program p;
    p.temps = arguments;
    p.definitions = calls;
    p.temps.insert(p.temps.end(), rest.temps.begin(), rest.temps.end());
    p.definitions.insert(p.definitions.end(), rest.definitions.begin(), rest.definitions.end());
    p.outputs = rest.outputs;
    p.notes = rest.notes;
    return p;
}

// Whether a candidate's shared partial sums and products are looked for: not in the
// derivatives of programs that had them shared already (the largest programs, where
// the product rule's terms pair in little more).
enum class Sharing { Share, AlreadyShared };

class Planner {
public:
    Planner(CodePlan& plan) : plan_(plan), model_(plan.model), n_(plan.model.dof()) {
        prefix_ = temporary_prefix(model_, "x");
        // The names a temporary cannot take: the model's, and the locals of the code.
        for (const auto& [name, symbol] : model_.symbols()) {
            (void)symbol;
            taken_.insert(name);
        }
        for (int i = 0; i < n_; ++i) {
            taken_.insert(model_.coordinate(i).name + "_dot");
            taken_.insert(model_.coordinate(i).name + "_ddot");
        }
        const auto qd = model_.qd(), qdd = model_.qdd();
        for (int i = 0; i < n_; ++i) {
            zero_qd_qdd_[qd[i]] = 0;
            zero_qd_qdd_[qdd[i]] = 0;
            zero_qdd_[qdd[i]] = 0;
        }
    }

    void run(const std::optional<Program>& crb_M, const std::optional<Program>& ne_tau,
             const std::optional<Program>& ne_tau_without_gravity, const std::optional<Program>& ne_gravity,
             bool with_regressor, bool adaptive, const RegressorResult* regressor_derived) {
        closed_form_ = plan_.lagrange.simplified;
        plan_dynamics(crb_M, ne_tau, ne_tau_without_gravity, ne_gravity);
        ArgumentNames names(model_);
        SharedMassMatrix shared = shared_mass_matrix(names);
        const std::string shared_name = plan_.mass_matrix.best().formulation + " (detail::mass_matrix)";
        plan_forward_dynamics(shared, shared_name, names, ne_tau.has_value() && crb_M.has_value(), ne_tau);
        plan_kinetic_energy(shared, shared_name, names);
        // mass_matrix runs the shared M when another function does.
        if (n_ > 0 && (plan_.forward_dynamics.best().calls_mass_matrix || plan_.kinetic_energy.best().calls_mass_matrix)) {
            Candidate& m = plan_.mass_matrix.candidates[plan_.mass_matrix.chosen];
            m.formulation = shared_name;
            m.program = with_calls(shared.arguments, shared.calls, {});
            m.calls_mass_matrix = true;
        }
        if (n_ > 0) plan_.shared_mass_matrix = std::move(shared);
        FunctionPlan& V = start(plan_.potential_energy, "potential_energy", {plan_.lagrange.V}, false);
        choose(V);
        plan_inverse_dynamics_derivatives();
        plan_.kinematics = plan_kinematics(model_, prefix_, taken_);
        if (with_regressor) plan_.regressor = plan_regressor(model_, prefix_, taken_, regressor_derived, adaptive);
    }

private:
    std::vector<ex> lower_M() const {
        std::vector<ex> M_lower;
        for (int i = 0; i < n_; ++i)
            for (int j = 0; j <= i; ++j) M_lower.push_back(plan_.lagrange.M[i][j]);
        return M_lower;
    }

    // h = H + G + D − Q, what forward dynamics subtracts from tau.
    std::vector<ex> h_vector() const {
        const Dynamics& d = plan_.lagrange;
        std::vector<ex> h;
        for (int i = 0; i < n_; ++i) h.push_back(d.H[i] + d.G[i] + d.D[i] - (d.Q.empty() ? ex(0) : d.Q[i]));
        return h;
    }

    // M, H, G, C and tau: Lagrange's closed forms against the recursions.
    void plan_dynamics(const std::optional<Program>& crb_M, const std::optional<Program>& ne_tau,
                       const std::optional<Program>& ne_tau_without_gravity, const std::optional<Program>& ne_gravity) {
        const Dynamics& d = plan_.lagrange;
        std::vector<ex> C_all;
        for (int i = 0; i < n_; ++i)
            for (int j = 0; j < n_; ++j) C_all.push_back(d.C[i][j]);

        FunctionPlan& M = start(plan_.mass_matrix, "mass_matrix", lower_M(), crb_M.has_value());
        if (crb_M) M.candidates.push_back(candidate("composite-rigid-body recursion", *crb_M));
        choose(M);

        FunctionPlan& H = start(plan_.bias, "bias", d.H, ne_tau_without_gravity.has_value());
        if (ne_tau_without_gravity)
            H.candidates.push_back(
                candidate("Newton-Euler recursion at qdd = 0", specialise(*ne_tau_without_gravity, zero_qdd_)));
        choose(H);

        FunctionPlan& G = start(plan_.gravity, "gravity", d.G, ne_gravity.has_value());
        if (ne_gravity)
            G.candidates.push_back(
                candidate("Newton-Euler recursion at qd = qdd = 0", specialise(*ne_gravity, zero_qd_qdd_)));
        choose(G);

        FunctionPlan& C = start(plan_.coriolis, "coriolis", C_all, crb_M.has_value());
        if (crb_M)
            C.candidates.push_back(candidate("Christoffel symbols of the composite-rigid-body M",
                                             christoffel_program(*crb_M, model_.q(), model_.qd())));
        choose(C);

        FunctionPlan& tau = start(plan_.inverse_dynamics, "inverse_dynamics", d.tau, ne_tau.has_value());
        if (ne_tau) tau.candidates.push_back(candidate("recursive Newton-Euler", *ne_tau));
        choose(tau);
    }

    // The chosen M as a function of its sines and cosines, for the functions that
    // run it besides mass_matrix.
    SharedMassMatrix shared_mass_matrix(ArgumentNames& names) const {
        const FunctionPlan& M = plan_.mass_matrix;
        SplitProgram M_split = split_calls(M.best().program, names);
        sort_by_coordinate(M_split, model_);
        SharedMassMatrix shared{M.best().formulation, M_split.arguments, M_split.calls, M_split.rest, {}};
        for (int i = 0, k = 0; i < n_; ++i)
            for (int j = 0; j <= i; ++j, ++k)
                shared.entries.push_back(shared.body.outputs[static_cast<size_t>(k)].is_zero()
                                             ? ex(0)
                                             : ex(GiNaC::symbol("M" + std::to_string(i) + "_" + std::to_string(j))));
        return shared;
    }

    // A candidate that calls the shared M: its operations include the M body's.
    Candidate calling_shared(const std::string& formulation, const SharedMassMatrix& shared, Program program) const {
        Candidate c{formulation, std::move(program), {}, true};
        c.operations = count_operations(c.program);
        c.operations += count_operations(shared.body);
        return c;
    }

    // forward_dynamics: M and h = H + G + D (a Cholesky solve follows): Lagrange's
    // together, or the shared M with the cheapest h when either is not Lagrange's.
    void plan_forward_dynamics(const SharedMassMatrix& shared, const std::string& shared_name, ArgumentNames& names,
                               bool recursions, const std::optional<Program>& ne_tau) {
        const std::vector<ex> h = h_vector();
        std::vector<ex> Mh = lower_M();
        Mh.insert(Mh.end(), h.begin(), h.end());
        FunctionPlan& F = start(plan_.forward_dynamics, "forward_dynamics", Mh, recursions);
        FunctionPlan h_plan = start_detached(h, ne_tau.has_value());
        if (ne_tau)
            h_plan.candidates.push_back(candidate("Newton-Euler recursion at qdd = 0", specialise(*ne_tau, zero_qdd_)));
        choose(h_plan);
        const Candidate& h_best = h_plan.best();
        if (plan_.mass_matrix.best().formulation != kClosedForm || h_best.formulation != kClosedForm) {
            const SplitProgram h_split = split_calls(h_best.program, names, &shared);
            std::vector<GiNaC::symbol> arguments = shared.arguments;
            std::vector<ex> calls = shared.calls;
            arguments.insert(arguments.end(), h_split.arguments.begin(), h_split.arguments.end());
            calls.insert(calls.end(), h_split.calls.begin(), h_split.calls.end());
            F.candidates.push_back(calling_shared("M by " + shared_name + ", H + G + D by " + h_best.formulation, shared,
                                                  with_calls(arguments, calls, h_split.rest)));
        }
        choose(F);
    }

    // kinetic_energy: Lagrange's T, or 1/2 qd' M qd over the shared M.
    void plan_kinetic_energy(const SharedMassMatrix& shared, const std::string& shared_name, ArgumentNames& names) {
        FunctionPlan& T = start(plan_.kinetic_energy, "kinetic_energy", {plan_.lagrange.T}, true);
        const Program quadratic = quadratic_form(shared.entries, model_.qd(), names);
        T.candidates.push_back(calling_shared("1/2 qd' M qd, M by " + shared_name, shared,
                                              with_calls(shared.arguments, shared.calls, quadratic)));
        choose(T);
    }

    // ∂tau/∂q and ∂tau/∂qd: each inverse_dynamics program differentiated as a
    // program, its sharing kept (forward mode, temporary by temporary).
    void plan_inverse_dynamics_derivatives() {
        std::vector<GiNaC::symbol> q_qd = model_.q();
        for (const auto& v : model_.qd()) q_qd.push_back(v);
        FunctionPlan& dtau = plan_.inverse_dynamics_derivatives;
        dtau = FunctionPlan{};
        dtau.function = "inverse_dynamics_derivatives";
        std::vector<CodePlan::PairedDerivatives> in_pairs;
        for (const Candidate& c : plan_.inverse_dynamics.candidates) {
            const ForwardTangents tangents = forward_tangents(c.program, q_qd, "_dt");
            dtau.candidates.push_back(candidate(c.formulation + ", differentiated",
                                                differentiate_program(c.program, q_qd, tangents),
                                                Sharing::AlreadyShared));
            dtau.candidates.push_back(candidate(c.formulation + ", differentiated in reverse mode",
                                                jacobian_by_vertex_elimination(c.program, q_qd, "_dv"),
                                                Sharing::AlreadyShared));
            if (std::optional<PairedProgram> paired = pair_tangents(c.program, q_qd, tangents, "_dp"))
                in_pairs.push_back({c.formulation + ", differentiated two directions at a time",
                                    std::move(paired->directions),
                                    candidate("", paired->program, Sharing::AlreadyShared)});
        }
        choose(dtau);
        // In pairs where that takes at most 85% of the operations: a pair's operations
        // cost more instructions than a scalar's (register copies, the pairs of
        // lanes(...) assembled); measured, PUMA 560 at 78% of the operations took 84%
        // of the instructions, the UR5 at 93% about as many.
        plan_.inverse_dynamics_derivatives_in_pairs.reset();
        for (auto& c : in_pairs) {
            const long ops = total_operations(c.candidate.operations);
            if (100 * ops <= 85 * total_operations(dtau.best().operations) &&
                (!plan_.inverse_dynamics_derivatives_in_pairs ||
                 ops < total_operations(plan_.inverse_dynamics_derivatives_in_pairs->candidate.operations)))
                plan_.inverse_dynamics_derivatives_in_pairs = std::move(c);
        }
    }

    // `raw` ready for code, with `sharing` its shared partial sums and products
    // computed once (common_operands.hpp) where that takes fewer operations.
    Candidate candidate(const std::string& formulation, const Program& raw, Sharing sharing = Sharing::Share) const {
        const Program lowered = lower_for_code(raw);
        Candidate c{formulation,
                    order_for_code(sharing == Sharing::Share ? share_common_operands(lowered) : lowered, prefix_, taken_),
                    {}};
        c.operations = count_operations(c.program);
        return c;
    }

    // A plan with Lagrange's closed form as its first candidate where it competes:
    // always when no recursion provides the function (`alternative` false).
    FunctionPlan start_detached(const std::vector<ex>& lagrange_outputs, bool alternative) const {
        FunctionPlan f;
        if (closed_form_ || !alternative)
            f.candidates.push_back(candidate(kClosedForm, eliminate_common_subexpressions(lagrange_outputs, "_c")));
        return f;
    }

    FunctionPlan& start(FunctionPlan& f, const std::string& name, const std::vector<ex>& lagrange_outputs,
                        bool alternative) const {
        f = start_detached(lagrange_outputs, alternative);
        f.function = name;
        return f;
    }

    // The cheapest candidate (the first on ties).
    static void choose(FunctionPlan& f) {
        f.chosen = 0;
        for (size_t i = 1; i < f.candidates.size(); ++i)
            if (total_operations(f.candidates[i].operations) < total_operations(f.candidates[f.chosen].operations))
                f.chosen = i;
    }

    CodePlan& plan_;
    const Model& model_;
    const int n_;
    bool closed_form_ = false;
    std::string prefix_;
    std::set<std::string> taken_;
    GiNaC::exmap zero_qdd_, zero_qd_qdd_;
};

}  // namespace

Program complete_program(const CodePlan& plan, const FunctionPlan& function, const Candidate& candidate) {
    if (!candidate.calls_mass_matrix) return candidate.program;
    const SharedMassMatrix& shared = *plan.shared_mass_matrix;
    Program p = candidate.program;  // defines the arguments
    p.temps.insert(p.temps.end(), shared.body.temps.begin(), shared.body.temps.end());
    p.definitions.insert(p.definitions.end(), shared.body.definitions.begin(), shared.body.definitions.end());
    p.notes.insert(shared.body.notes.begin(), shared.body.notes.end());
    const std::vector<ex>& M = shared.body.outputs;  // the lower triangle
    if (&function == &plan.kinetic_energy) {
        GiNaC::exmap entry_values;
        for (size_t k = 0; k < M.size(); ++k)
            if (!shared.entries[k].is_zero()) entry_values[shared.entries[k]] = M[k];
        p.outputs = {candidate.program.outputs.at(0).subs(entry_values, kNoPattern)};
    } else {
        p.outputs = M;
        if (&function == &plan.forward_dynamics)
            p.outputs.insert(p.outputs.end(), candidate.program.outputs.begin(), candidate.program.outputs.end());
    }
    return p;
}

CodePlan plan_code(const Model& model, const Dynamics& derived, const CodeOptions& options) {
    CodePlan plan;
    plan.baked = options.bake;
    plan.model = bake_parameters(model, options.bake);
    const bool lagrange = derived.method == Method::Lagrange;
    if (lagrange && options.bake.empty()) {
        plan.lagrange = derived;
    } else {
        // The baked model is derived as a Lagrange `derived` was (simplified or not).
        DeriveOptions derive;
        if (lagrange && !derived.simplified) derive.simplify = SimplifyMode::Never;
        plan.lagrange = derive_lagrange(plan.model, derive);
    }
    std::optional<Program> ne_tau, ne_tau_without_gravity, ne_gravity;
#ifdef EOMGEN_HAVE_NEWTON_EULER
    NewtonEulerOptions with;
    with.with_gravity = true;
    ne_tau = newton_euler_tau_program(plan.model, with);
    NewtonEulerOptions without;
    without.with_gravity = false;
    ne_tau_without_gravity = newton_euler_tau_program(plan.model, without);
    // G = τ(q, 0, 0) without the loads' Q (with them, τ at q̇ = q̈ = 0 is G − Q).
    ne_gravity = ne_tau;
    if (!plan.model.loads.empty()) {
        NewtonEulerOptions unloaded = with;
        unloaded.with_loads = false;
        ne_gravity = newton_euler_tau_program(plan.model, unloaded);
    }
#endif
    const std::optional<Program> crb_M = composite_rigid_body_mass_matrix(plan.model);
    plan.model_file = model.source.empty() ? "<built-in>" : std::filesystem::path(model.source).filename().string();
    plan.namespace_name = options.namespace_name.empty() ? "eom::" + model.name : options.namespace_name;
    Planner(plan).run(crb_M, ne_tau, ne_tau_without_gravity, ne_gravity, options.regressor, options.adaptive,
                      options.bake.empty() ? options.regressor_derived : nullptr);
    return plan;
}

}  // namespace eomgen
