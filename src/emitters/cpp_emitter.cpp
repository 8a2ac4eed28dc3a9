#include "emitters/cpp_emitter.hpp"

#include <array>
#include <functional>
#include <cctype>
#include <set>
#include <sstream>

#include "emitters/cpp_expression.hpp"
#include "emitters/json.hpp"
#include "emitters/templates.hpp"
#include "simplification/program_derivative.hpp"
#include "simplification/program_transforms.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

// Names the generated code declares itself; a coordinate with one of these names
// is read as q[i] instead of getting a local variable of its own name.
const std::set<std::string> kReserved = {
    "q", "qd", "qdd", "tau", "p", "M", "H", "G", "C", "h", "T", "V", "llt", "dof", "Vector", "Matrix",
    "Parameters", "Eigen", "std", "mass_matrix", "bias", "gravity", "coriolis", "inverse_dynamics",
    "forward_dynamics", "kinetic_energy", "potential_energy", "auto", "break", "case", "char", "const",
    "continue", "default", "do", "double", "else", "enum", "extern", "float", "for", "goto", "if", "inline",
    "int", "long", "register", "return", "short", "signed", "sizeof", "static", "struct", "switch", "typedef",
    "union", "unsigned", "void", "volatile", "while", "class", "delete", "new", "this", "template", "typename",
    "namespace", "using", "operator", "private", "public", "protected", "virtual", "friend", "true", "false",
    "try", "catch", "throw", "bool", "and", "or", "not", "xor"};

// Text for a // comment: one line, and no backslash at its end (with the newline
// after it, a backslash would continue the comment onto the next line of code).
std::string one_line(const std::string& s) {
    std::string out;
    for (char c : s) out += (c == '\n' || c == '\r') ? ' ' : c;
    while (!out.empty() && (out.back() == '\\' || std::isspace(static_cast<unsigned char>(out.back())))) out.pop_back();
    return out;
}

// The function arguments a body may read.
enum Arg { ArgQ = 1, ArgQd = 2, ArgQdd = 4 };

// One candidate program for a function's outputs.
struct Candidate {
    std::string formulation;
    Program program;  // prepared for code
    OperationCount ops;
};

Candidate candidate(const std::string& formulation, const Program& raw, const std::string& prefix) {
    Candidate c{formulation, prepare_for_code(raw, prefix), {}};
    c.ops = count_operations(c.program);
    return c;
}

std::string ops_text(const OperationCount& c) {
    std::ostringstream s;
    s << c.multiplications << " mul, " << c.additions << " add";
    if (c.divisions) s << ", " << c.divisions << " div";
    s << ", " << c.calls << " calls";
    return s.str();
}

// Index of the cheapest candidate (first on ties).
size_t cheapest(const std::vector<Candidate>& cs) {
    size_t best = 0;
    for (size_t i = 1; i < cs.size(); ++i)
        if (total_operations(cs[i].ops) < total_operations(cs[best].ops)) best = i;
    return best;
}

class Emitter {
public:
    explicit Emitter(const CppInputs& in) : in_(in), model_(in.model), n_(in.model.dof()) {
        prefix_ = temporary_prefix(model_, "x");
        for (int i = 0; i < n_; ++i) {
            const Joint& j = model_.coordinate(i);
            const bool local = !kReserved.count(j.name);
            const std::string idx = "[" + std::to_string(i) + "]";
            coordinate_names_.push_back({local ? j.name : "q" + idx, local ? j.name + "_dot" : "qd" + idx,
                                         local ? j.name + "_ddot" : "qdd" + idx});
            names_[j.q] = coordinate_names_.back()[0];
            names_[j.qd] = coordinate_names_.back()[1];
            names_[j.qdd] = coordinate_names_.back()[2];
        }
        for (const auto& par : model_.parameters) names_[par.symbol] = "p." + par.name;
        const auto q = model_.q(), qd = model_.qd(), qdd = model_.qdd();
        for (int i = 0; i < n_; ++i) {
            zero_qd_[qd[i]] = 0;
            zero_qdd_[qdd[i]] = 0;
            zero_qd_qdd_[qd[i]] = 0;
            zero_qd_qdd_[qdd[i]] = 0;
        }
    }

    CppCode run() {
        const Dynamics& d = in_.lagrange;
        std::map<std::string, std::string> v;
        v["version"] = EOMGEN_VERSION;
        v["model_file"] = in_.model_file;
        v["title"] = one_line(model_.title.empty() ? model_.name : model_.title + " (" + model_.name + ")");
        std::string coords;
        for (int i = 0; i < n_; ++i) coords += (i ? ", " : "") + model_.coordinate(i).name;
        v["coordinates"] = coords.empty() ? "none" : coords;
        std::string baked;
        for (const auto& b : in_.baked) baked += (baked.empty() ? "" : ", ") + b;
        v["baked"] = baked.empty() ? "none" : baked;
        v["namespace"] = in_.namespace_name;
        v["dof"] = std::to_string(n_);
        v["parameters"] = parameters_text();

        // Lagrange outputs.
        std::vector<ex> M_lower, h;
        for (int i = 0; i < n_; ++i)
            for (int j = 0; j <= i; ++j) M_lower.push_back(d.M[i][j]);
        for (int i = 0; i < n_; ++i) h.push_back(d.H[i] + d.G[i] + d.D[i]);
        std::vector<ex> C_all;
        for (int i = 0; i < n_; ++i)
            for (int j = 0; j < n_; ++j) C_all.push_back(d.C[i][j]);
        const std::string closed_form_name = "Lagrange closed form";
        auto lagrange = [&](const std::vector<ex>& outs) {
            return candidate(closed_form_name, eliminate_common_subexpressions(outs, "_c"), prefix_);
        };
        // The Lagrange results compete where they are in closed form (small models).
        // Kept as shared graphs (large models), they are always far larger than the
        // recursions' programs, and preparing them as candidates would cost more than
        // everything else: they are used only where no recursion provides a function.
        const bool closed_form = d.simplified;
        auto candidates = [&](const std::vector<ex>& outs, bool alternative) {
            std::vector<Candidate> cs;
            if (closed_form || !alternative) cs.push_back(lagrange(outs));
            return cs;
        };

        // mass_matrix
        std::vector<Candidate> M_c = candidates(M_lower, in_.composite_rigid_body_mass_matrix.has_value());
        if (in_.composite_rigid_body_mass_matrix)
            M_c.push_back(candidate("composite-rigid-body recursion", *in_.composite_rigid_body_mass_matrix, prefix_));
        const size_t M_best = cheapest(M_c);
        v["mass_matrix"] = matrix_body("mass_matrix", "M", M_c, M_best, true, ArgQ);

        // bias
        std::vector<Candidate> H_c = candidates(d.H, in_.newton_euler_tau_without_gravity.has_value());
        if (in_.newton_euler_tau_without_gravity)
            H_c.push_back(candidate("Newton-Euler recursion at qdd = 0",
                                    specialise(*in_.newton_euler_tau_without_gravity, zero_qdd_), prefix_));
        v["bias"] = vector_body("bias", "H", H_c, ArgQ | ArgQd);

        // gravity
        std::vector<Candidate> G_c = candidates(d.G, in_.newton_euler_tau.has_value());
        if (in_.newton_euler_tau)
            G_c.push_back(candidate("Newton-Euler recursion at qd = qdd = 0",
                                    specialise(*in_.newton_euler_tau, zero_qd_qdd_), prefix_));
        v["gravity"] = vector_body("gravity", "G", G_c, ArgQ);

        // coriolis: the Christoffel symbols of the closed-form M, or of the
        // composite-rigid-body M differentiated as a program (forward mode).
        std::vector<Candidate> C_c = candidates(C_all, in_.composite_rigid_body_mass_matrix.has_value());
        if (in_.composite_rigid_body_mass_matrix) {
            const auto q = model_.q(), qd = model_.qd();
            const Program dM = differentiate_program(*in_.composite_rigid_body_mass_matrix, q, "_dm");
            const size_t lower = static_cast<size_t>(n_ * (n_ + 1) / 2);
            auto dM_at = [&](int k, int i, int j) {  // ∂M_ij/∂q_k
                if (i < j) std::swap(i, j);
                return dM.outputs[static_cast<size_t>(k) * lower + static_cast<size_t>(i * (i + 1) / 2 + j)];
            };
            Program Cp;
            Cp.temps = dM.temps;
            Cp.definitions = dM.definitions;
            for (int i = 0; i < n_; ++i)
                for (int j = 0; j < n_; ++j) {
                    ex c = 0;
                    for (int k = 0; k < n_; ++k) c += (dM_at(k, i, j) + dM_at(j, i, k) - dM_at(i, j, k)) / 2 * qd[k];
                    Cp.outputs.push_back(c);
                }
            C_c.push_back(candidate("Christoffel symbols of the composite-rigid-body M", Cp, prefix_));
        }
        v["coriolis"] = matrix_body("coriolis", "C", C_c, cheapest(C_c), false, ArgQ | ArgQd);

        // inverse_dynamics
        std::vector<Candidate> tau_c = candidates(d.tau, in_.newton_euler_tau.has_value());
        if (in_.newton_euler_tau) tau_c.push_back(candidate("recursive Newton-Euler", *in_.newton_euler_tau, prefix_));
        v["inverse_dynamics"] = vector_body("inverse_dynamics", "tau", tau_c, ArgQ | ArgQd | ArgQdd);

        // forward_dynamics: M and h = H + G + D, then a Cholesky solve.
        std::vector<ex> Mh = M_lower;
        Mh.insert(Mh.end(), h.begin(), h.end());
        const bool h_alternative = in_.newton_euler_tau.has_value();
        std::vector<Candidate> F_c = candidates(Mh, h_alternative && in_.composite_rigid_body_mass_matrix.has_value());
        {
            // The cheapest M with the cheapest h, when either is not Lagrange's.
            std::vector<Candidate> h_c = candidates(h, h_alternative);
            if (in_.newton_euler_tau)
                h_c.push_back(candidate("Newton-Euler recursion at qdd = 0", specialise(*in_.newton_euler_tau, zero_qdd_),
                                        prefix_));
            const size_t h_best = cheapest(h_c);
            auto is_lagrange = [&](const Candidate& c) { return c.formulation == closed_form_name; };
            if (!is_lagrange(M_c[M_best]) || !is_lagrange(h_c[h_best]))
                F_c.push_back(candidate("M by " + M_c[M_best].formulation + ", H + G + D by " + h_c[h_best].formulation,
                                        concatenate({M_c[M_best].program, h_c[h_best].program}, "_f"), prefix_));
        }
        v["forward_dynamics"] = forward_body(F_c);

        // kinetic_energy: Lagrange's T, or 1/2 qd' M qd over the cheapest M.
        std::vector<Candidate> T_c = candidates({d.T}, true);
        {
            Program Tp = M_c[M_best].program;
            const auto qd = model_.qd();
            ex T = 0;
            size_t k = 0;
            for (int i = 0; i < n_; ++i) {
                ex row = 0;
                for (int j = 0; j < i; ++j) row += Tp.outputs[k++] * qd[j];
                row += Tp.outputs[k++] * qd[i] / 2;
                T += qd[i] * row;
            }
            Tp.outputs = {T};
            T_c.push_back(candidate("1/2 qd' M qd, M by " + M_c[M_best].formulation, Tp, prefix_));
        }
        v["kinetic_energy"] = scalar_body("kinetic_energy", T_c, ArgQ | ArgQd);
        v["potential_energy"] = scalar_body("potential_energy", {lagrange({d.V})}, ArgQ);

        CppCode code;
        code.text = fill_template(cpp_header_template(), v);
        code.functions = std::move(stats_);
        return code;
    }

private:
    std::string parameters_text() const {
        std::string s;
        for (const auto& par : model_.parameters) {
            s += "    double " + par.name + " = " + (par.value ? cpp_double(*par.value) : std::string("0.0")) + ";";
            std::string doc = one_line(par.doc);
            if (!par.value) doc += std::string(doc.empty() ? "" : "; ") + "no default in the model";
            if (!doc.empty()) s += "  ///< " + doc;
            s += "\n";
        }
        return s;
    }

    // The comment on the derivation used, the local copies of the coordinates it
    // reads, (void) for unread arguments, and the temporaries.
    std::string prologue(const std::string& function, const std::vector<Candidate>& cs, size_t best, int args,
                         const Program& p) {
        std::ostringstream s;
        const Candidate& c = cs[best];
        s << "    // " << c.formulation << ": " << ops_text(c.ops) << ".\n";
        for (size_t i = 0; i < cs.size(); ++i)
            if (i != best) s << "    // (" << cs[i].formulation << " would take " << ops_text(cs[i].ops) << ".)\n";
        stats_.push_back({function, c.formulation, c.ops, static_cast<long>(p.temps.size())});

        std::set<ex, GiNaC::ex_is_less> used;
        std::function<void(const ex&)> collect = [&](const ex& e) {
            if (GiNaC::is_a<GiNaC::symbol>(e)) {
                used.insert(e);
                return;
            }
            for (size_t i = 0; i < e.nops(); ++i) collect(e.op(i));
        };
        for (const auto& e : p.definitions) collect(e);
        for (const auto& e : p.outputs) collect(e);
        bool q_used = false, qd_used = false, qdd_used = false, p_used = false;
        const auto q = model_.q(), qd = model_.qd(), qdd = model_.qdd();
        std::string locals;
        for (int i = 0; i < n_; ++i) {
            const std::string idx = "[" + std::to_string(i) + "]";
            if (used.count(q[i])) {
                q_used = true;
                if (coordinate_names_[i][0] != "q" + idx)
                    locals += "    const double " + coordinate_names_[i][0] + " = q" + idx + ";\n";
            }
        }
        for (int i = 0; i < n_; ++i) {
            const std::string idx = "[" + std::to_string(i) + "]";
            if (used.count(qd[i])) {
                qd_used = true;
                if (coordinate_names_[i][1] != "qd" + idx)
                    locals += "    const double " + coordinate_names_[i][1] + " = qd" + idx + ";\n";
            }
        }
        for (int i = 0; i < n_; ++i) {
            const std::string idx = "[" + std::to_string(i) + "]";
            if (used.count(qdd[i])) {
                qdd_used = true;
                if (coordinate_names_[i][2] != "qdd" + idx)
                    locals += "    const double " + coordinate_names_[i][2] + " = qdd" + idx + ";\n";
            }
        }
        for (const auto& par : model_.parameters)
            if (used.count(par.symbol)) p_used = true;
        if ((args & ArgQ) && !q_used) s << "    (void)q;\n";
        if ((args & ArgQd) && !qd_used) s << "    (void)qd;\n";
        if ((args & ArgQdd) && !qdd_used) s << "    (void)qdd;\n";
        if (!p_used) s << "    (void)p;\n";
        s << locals;
        SymbolNames names = names_;
        for (size_t i = 0; i < p.temps.size(); ++i) names[p.temps[i]] = p.temps[i].get_name();
        for (size_t i = 0; i < p.temps.size(); ++i)
            s << "    const double " << p.temps[i].get_name() << " = " << cpp_expression(p.definitions[i], names) << ";\n";
        names_with_temps_ = std::move(names);
        return s.str();
    }

    std::string expr(const ex& e) const { return cpp_expression(e, names_with_temps_); }

    static bool any_zero(const std::vector<ex>& es) {
        for (const auto& e : es)
            if (e.is_zero()) return true;
        return false;
    }

    // A matrix: `symmetric` means the outputs are the lower triangle, mirrored.
    std::string matrix_body(const std::string& function, const std::string& var, const std::vector<Candidate>& cs,
                            size_t best, bool symmetric, int args) {
        const Program& p = cs[best].program;
        std::string s = prologue(function, cs, best, args, p);
        s += fill_matrix(var, p.outputs, 0, symmetric);
        s += "    return " + var + ";\n";
        return s;
    }

    std::string fill_matrix(const std::string& var, const std::vector<ex>& outs, size_t first, bool symmetric) const {
        std::vector<ex> entries(outs.begin() + first,
                                outs.begin() + first + (symmetric ? n_ * (n_ + 1) / 2 : n_ * n_));
        std::string s = "    Matrix " + var + ";\n";
        if (any_zero(entries)) s += "    " + var + ".setZero();\n";
        size_t k = 0;
        std::string mirror;
        for (int i = 0; i < n_; ++i)
            for (int j = 0; j < (symmetric ? i + 1 : n_); ++j) {
                const ex& e = entries[k++];
                if (e.is_zero()) continue;
                const std::string ij = var + "(" + std::to_string(i) + ", " + std::to_string(j) + ")";
                s += "    " + ij + " = " + expr(e) + ";\n";
                if (symmetric && i != j)
                    mirror += "    " + var + "(" + std::to_string(j) + ", " + std::to_string(i) + ") = " + ij + ";\n";
            }
        return s + mirror;
    }

    std::string fill_vector(const std::string& var, const std::vector<ex>& outs, size_t first) const {
        std::vector<ex> entries(outs.begin() + first, outs.begin() + first + n_);
        std::string s = "    Vector " + var + ";\n";
        if (any_zero(entries)) s += "    " + var + ".setZero();\n";
        for (int i = 0; i < n_; ++i)
            if (!entries[i].is_zero()) s += "    " + var + "[" + std::to_string(i) + "] = " + expr(entries[i]) + ";\n";
        return s;
    }

    std::string vector_body(const std::string& function, const std::string& var, const std::vector<Candidate>& cs,
                            int args) {
        const size_t best = cheapest(cs);
        const Program& p = cs[best].program;
        std::string s = prologue(function, cs, best, args, p);
        s += fill_vector(var, p.outputs, 0);
        s += "    return " + var + ";\n";
        return s;
    }

    std::string forward_body(const std::vector<Candidate>& cs) {
        const size_t best = cheapest(cs);
        const Program& p = cs[best].program;
        std::string s = prologue("forward_dynamics", cs, best, ArgQ | ArgQd, p);
        s += fill_matrix("M", p.outputs, 0, true);
        s += fill_vector("h", p.outputs, n_ * (n_ + 1) / 2);
        s += "    // M qdd = tau - h by the Cholesky factorisation M = L L' (fixed size: no heap).\n";
        s += "    const Eigen::LLT<Matrix> llt(M);\n";
        s += "    return llt.solve(tau - h);\n";
        return s;
    }

    std::string scalar_body(const std::string& function, const std::vector<Candidate>& cs, int args) {
        const size_t best = cheapest(cs);
        const Program& p = cs[best].program;
        std::string s = prologue(function, cs, best, args, p);
        s += "    return " + expr(p.outputs[0]) + ";\n";
        return s;
    }

    const CppInputs& in_;
    const Model& model_;
    const int n_;
    std::string prefix_;
    std::vector<std::array<std::string, 3>> coordinate_names_;
    SymbolNames names_, names_with_temps_;
    GiNaC::exmap zero_qd_, zero_qdd_, zero_qd_qdd_;
    std::vector<CppFunctionStats> stats_;
};

}  // namespace

CppCode emit_cpp(const CppInputs& inputs) { return Emitter(inputs).run(); }

}  // namespace eomgen
