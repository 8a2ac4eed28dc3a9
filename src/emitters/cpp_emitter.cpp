#include "emitters/cpp_emitter.hpp"

#include "emitters/cpp_declared_names.hpp"

#include <array>
#include <functional>
#include <cctype>
#include <map>
#include <set>
#include <sstream>

#include "emitters/code_text.hpp"
#include "emitters/cpp_expression.hpp"
#include "emitters/straight_line_code.hpp"
#include "simplification/canonical_order.hpp"
#include "simplification/paired_derivative.hpp"
#include "emitters/templates.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

// Names the generated code declares itself; a coordinate with one of these names
// is read as q[i] instead of getting a local variable of its own name.
// The names a body of the header may meet besides the templates' own declarations
// (read from the templates, cpp_declared_names.hpp): the arguments, results and
// locals this emitter writes, the namespaces the bodies name, the C++ keywords, and
// the elementary functions (declared in the bodies with `using std::NAME;`).
const std::set<std::string> kBodyNames = {
    "q", "qd", "qdd", "tau", "p", "M", "H", "G", "C", "h", "T", "V", "L", "X", "c", "Q", "J", "f_ext", "frame",
    "dtau_dq", "dtau_dqd", "dtau_pair", "lanes", "dqdd_dq", "dqdd_dqd", "dqdd_dtau", "forward_dynamics_terms",
    "qd_r", "qdd_r", "Eigen", "std", "auto",
    "break", "case", "char", "const",
    "continue", "default", "do", "double", "else", "enum", "extern", "float", "for", "goto", "if", "inline",
    "int", "long", "register", "return", "short", "signed", "sizeof", "static", "struct", "switch", "typedef",
    "union", "unsigned", "void", "volatile", "while", "class", "delete", "new", "this", "template", "typename",
    "namespace", "using", "operator", "private", "public", "protected", "virtual", "friend", "true", "false",
    "try", "catch", "throw", "bool", "and", "or", "not", "xor",
    "sin", "cos", "tan", "sqrt", "exp", "log", "pow", "abs", "tanh", "sinh", "cosh", "asin", "acos", "atan", "atan2"};

// Names a coordinate's local may not take: kBodyNames and every name the templates declare.
const std::set<std::string>& reserved_names() {
    static const std::set<std::string> names = [] {
        std::set<std::string> all = kBodyNames;
        for (const char* t : {cpp_header_template(), regressor_template(), base_regressor_template(),
                              adaptive_regressor_template()}) {
            const std::set<std::string> declared = cpp_declared_names(t);
            all.insert(declared.begin(), declared.end());
        }
        return all;
    }();
    return names;
}


// How the header's bodies write a straight-line program (straight_line_code.hpp):
// locals `const Scalar x = ...;`, parameters `p.NAME`, calls collected in `functions`.
CodeStyle cpp_style(std::set<std::string>* functions) {
    CodeStyle style;
    style.expression = cpp_syntax(functions);
    style.indent = "    ";
    style.comment = "//";
    style.reserved = reserved_names();
    style.element = [](const std::string& array, int i) { return array + "[" + std::to_string(i) + "]"; };
    style.parameter = [](const std::string& field) { return "p." + field; };
    style.define = [](const std::string& name, const std::string& value) {
        return "const Scalar " + name + " = " + value + ";";
    };
    style.end_of_statement = ";";
    return style;
}

class Emitter {
public:
    explicit Emitter(const CodePlan& plan)
        : plan_(plan), model_(plan.model), n_(plan.model.dof()), code_(plan.model, cpp_style(&functions_)),
          names_(code_.names()) {}

    CppCode run() {
        std::map<std::string, std::string> v;
        v["version"] = EOMGEN_VERSION;
        v["model_file"] = comment_text(plan_.model_file);
        v["title"] = comment_text(model_.title.empty() ? model_.name : model_.title + " (" + model_.name + ")");
        std::string coords;
        for (int i = 0; i < n_; ++i) coords += (i ? ", " : "") + model_.coordinate(i).name;
        v["coordinates"] = coords.empty() ? "none" : coords;
        if (const std::string coupled = model_.couplings_text(); !coupled.empty())
            v["coordinates"] += " (coupled joints, no coordinates of their own: " + coupled + ")";
        std::string baked;
        for (const auto& b : plan_.baked) baked += (baked.empty() ? "" : ", ") + b;
        v["baked"] = baked.empty() ? "none" : baked;
        v["namespace"] = plan_.namespace_name;
        v["dof"] = std::to_string(n_);
        v["parameters"] = parameters_text();
        v["detail"] = detail_text();
        v["mass_matrix"] = with_usings(matrix_body(plan_.mass_matrix, "M", true, ReadsQ));
        v["bias"] = with_usings(vector_body(plan_.bias, "H", ReadsQ | ReadsQd));
        v["gravity"] = with_usings(vector_body(plan_.gravity, "G", ReadsQ));
        v["coriolis"] = with_usings(matrix_body(plan_.coriolis, "C", false, ReadsQ | ReadsQd));
        v["inverse_dynamics"] = with_usings(vector_body(plan_.inverse_dynamics, "tau", ReadsQ | ReadsQd | ReadsQdd));
        v["forward_dynamics"] = with_usings(forward_body(plan_.forward_dynamics));
        v["kinetic_energy"] = with_usings(scalar_body(plan_.kinetic_energy, ReadsQ | ReadsQd));
        v["potential_energy"] = with_usings(scalar_body(plan_.potential_energy, ReadsQ));
        v["inverse_dynamics_derivatives"] = with_usings(derivatives_body(plan_.inverse_dynamics_derivatives));
        v["forward_dynamics_derivatives"] = forward_derivatives_body();
        kinematics(v);
        v["regressor"] = regressor();

        CppCode code;
        code.text = fill_template(cpp_header_template(), v);
        code.functions = std::move(stats_);
        return code;
    }

private:
    std::string parameters_text() const {
        std::string s;
        for (const auto& par : model_.parameters) {
            s += "    Scalar " + par.name + " = Scalar(" + (par.value ? cpp_double(*par.value) : std::string("0.0")) + ");";
            std::string doc = comment_text(par.doc);
            if (!par.value) doc += std::string(doc.empty() ? "" : "; ") + "no default in the model";
            if (!doc.empty()) s += "  ///< " + doc;
            s += "\n";
        }
        return s;
    }

    // The comment on the derivation used and the statements of its program.
    std::string prologue(const FunctionPlan& f, int args, int passed = ReadsQ | ReadsP) {
        const Candidate& c = f.best();
        return comment(f) + statements(c.program, args, c.calls_mass_matrix ? passed : 0);
    }

    // The comment on the derivation used (and the function's --stats line).
    std::string comment(const FunctionPlan& f) {
        const Candidate& c = f.best();
        stats_.push_back({f.function, c.formulation, c.operations, temporaries(c)});
        return code_.derivation_comment(f);
    }

    long temporaries(const Candidate& c) const {
        long t = static_cast<long>(c.program.temps.size());
        if (c.calls_mass_matrix) t += static_cast<long>(plan_.shared_mass_matrix->body.temps.size());
        return t;
    }

    // Which temporaries are computed together: a sine and a cosine of the same
    // argument (detail::sincos) where the first of the two is defined, and two such
    // pairs (detail::sincos_pair) where the first is defined, when the second's
    // argument is known there (the joints' own angles always are); in order of
    // definition, each with the next that can.
    struct SinCosPlan {
        std::vector<long> partner;   // the other of a pair, or -1
        std::vector<long> joined;    // first of a pair -> first of the pair computed with it
        std::vector<bool> deferred;  // first of a pair computed with an earlier one
    };
    static bool is_call(const ex& d, const char* fn) {
        return GiNaC::is_a<GiNaC::function>(d) && d.nops() == 1 && GiNaC::ex_to<GiNaC::function>(d).get_name() == fn;
    }
    static SinCosPlan sincos_plan(const Program& p) {
        const size_t count = p.temps.size();
        SinCosPlan plan{std::vector<long>(count, -1), std::vector<long>(count, -1), std::vector<bool>(count, false)};
        std::map<ex, size_t, GiNaC::ex_is_less> sine_of, cosine_of;  // argument -> temporary
        for (size_t i = 0; i < count; ++i) {
            if (is_call(p.definitions[i], "sin")) sine_of.emplace(p.definitions[i].op(0), i);
            if (is_call(p.definitions[i], "cos")) cosine_of.emplace(p.definitions[i].op(0), i);
        }
        for (const auto& [argument, i] : sine_of)
            if (auto it = cosine_of.find(argument); it != cosine_of.end()) {
                plan.partner[i] = static_cast<long>(it->second);
                plan.partner[it->second] = static_cast<long>(i);
            }
        std::map<ex, size_t, GiNaC::ex_is_less> index_of;  // temporary -> its index
        for (size_t i = 0; i < count; ++i) index_of.emplace(p.temps[i], i);
        const auto known_before = [&](const ex& e, size_t position) {
            for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
                if (auto found = index_of.find(*it); found != index_of.end() && found->second >= position) return false;
            return true;
        };
        for (size_t i = 0; i < count; ++i) {
            if (plan.partner[i] < static_cast<long>(i) || plan.deferred[i]) continue;  // not the first of a pair, or taken
            for (size_t j = i + 1; j < count; ++j)
                if (plan.partner[j] > static_cast<long>(j) && !plan.deferred[j] &&
                    known_before(p.definitions[j].op(0), i)) {
                    plan.joined[i] = static_cast<long>(j);
                    plan.deferred[j] = true;
                    break;
                }
        }
        return plan;
    }

    // (void) for the arguments in `args` that neither `p` nor a call (`passed`)
    // reads, the local copies of the coordinates `p` reads, and the temporaries: a
    // sine and a cosine of one argument computed together (sincos_plan), a temporary
    // of two directions of a derivative as detail::lanes (paired_derivative.hpp).
    std::string statements(const Program& p, int args, int passed) {
        const SinCosPlan plan = sincos_plan(p);
        GiNaC::exset pairs = paired_temporaries(p);
        const auto sine_first = [&](size_t i) {
            const size_t si = is_call(p.definitions[i], "sin") ? i : static_cast<size_t>(plan.partner[i]);
            return std::pair<size_t, size_t>(si, si == i ? static_cast<size_t>(plan.partner[i]) : i);
        };
        StraightLineCode::TemporaryWriter writer;
        writer.skip = [&](size_t i) {
            return (plan.partner[i] >= 0 && static_cast<size_t>(plan.partner[i]) < i) || plan.deferred[i];
        };
        writer.write = [&](size_t i, const SymbolNames& names) {
            const auto name = [&](size_t k) { return names.at(p.temps[k]); };
            const auto argument = [&](size_t k) { return cpp_expression(p.definitions[k].op(0), names, &functions_); };
            std::ostringstream s;
            if (plan.partner[i] >= 0 && plan.joined[i] >= 0) {
                const auto [si, ci] = sine_first(i);
                const auto [sj, cj] = sine_first(static_cast<size_t>(plan.joined[i]));
                s << "    Scalar " << name(si) << ", " << name(ci) << ", " << name(sj) << ", " << name(cj) << ";\n"
                  << "    detail::sincos_pair<Scalar>(" << argument(si) << ", " << argument(sj) << ", " << name(si) << ", "
                  << name(ci) << ", " << name(sj) << ", " << name(cj) << ");\n";
            } else if (plan.partner[i] >= 0) {
                const auto [si, ci] = sine_first(i);
                s << "    Scalar " << name(si) << ", " << name(ci) << ";\n"
                  << "    detail::sincos<Scalar>(" << argument(si) << ", " << name(si) << ", " << name(ci) << ");\n";
            } else if (pairs.count(p.temps[i])) {
                s << "    const detail::lanes<Scalar> " << name(i) << " = " << pair_expression(p.definitions[i], names, pairs)
                  << ";\n";
            } else {
                s << "    const Scalar " << name(i) << " = " << cpp_expression(p.definitions[i], names, &functions_)
                  << ";\n";
            }
            return s.str();
        };
        StraightLineCode::Statements st = code_.statements(p, passed, &writer);
        std::string s;
        if ((args & ReadsQ) && !(st.reads & ReadsQ)) s += "    (void)q;\n";
        if ((args & ReadsQd) && !(st.reads & ReadsQd)) s += "    (void)qd;\n";
        if ((args & ReadsQdd) && !(st.reads & ReadsQdd)) s += "    (void)qdd;\n";
        if (!(st.reads & ReadsP)) s += "    (void)p;\n";
        names_with_temps_ = std::move(st.names);
        pairs_ = std::move(pairs);
        return s + st.locals + st.temporaries;
    }

    // A pair's expression (paired_derivative.hpp): a sum of terms c*t, c a scalar
    // expression and t a pair, and of lanes calls; each product written as the
    // scalar's value times the pair (one multiplication of a pair).
    std::string pair_expression(const ex& e, const SymbolNames& names, const GiNaC::exset& pairs) {
        const auto is_pair = [&](const ex& x) {
            return is_lanes_call(x) || (GiNaC::is_a<GiNaC::symbol>(x) && pairs.count(x));
        };
        const auto pair_text = [&](const ex& x) {
            if (!is_lanes_call(x)) return names.at(x);
            return "detail::lanes<Scalar>(" + cpp_expression(x.op(0), names, &functions_) + ", " +
                   cpp_expression(x.op(1), names, &functions_) + ")";
        };
        // (negated, text) of one term.
        const auto term = [&](const ex& t) -> std::pair<bool, std::string> {
            if (is_pair(t)) return {false, pair_text(t)};
            if (!GiNaC::is_a<GiNaC::mul>(t)) throw std::logic_error("generated code: a scalar term in a pair's sum");
            // The scalar factors first (their product is one scalar), then the pairs
            // (lanes(c1, c2) t multiplies lane by lane).
            std::string pair_factors;
            GiNaC::exvector rest;
            for (const ex& f : order_.operands(t)) {  // in an order of their own, not GiNaC's
                if (!is_pair(f)) {
                    rest.push_back(f);
                    continue;
                }
                pair_factors += (pair_factors.empty() ? "" : "*") + pair_text(f);
            }
            if (pair_factors.empty()) throw std::logic_error("generated code: a scalar term in a pair's sum");
            ex c = GiNaC::mul(rest);
            const bool negated = order_.sign(c) < 0;
            if (negated) c = -c;
            if (c.is_equal(1)) return {negated, pair_factors};
            std::string scalar = cpp_expression(c, names, &functions_);
            if (GiNaC::is_a<GiNaC::add>(c)) scalar = "(" + scalar + ")";
            return {negated, scalar + "*" + pair_factors};
        };
        const std::vector<ex> terms = GiNaC::is_a<GiNaC::add>(e) ? order_.operands(e) : std::vector<ex>{e};
        std::string out;
        for (const ex& t : terms) {
            const auto [negated, text] = term(t);
            out += out.empty() ? (negated ? "-" : "") : (negated ? " - " : " + ");
            out += text;
        }
        return out;
    }

    std::string expr(const ex& e) { return cpp_expression(e, names_with_temps_, &functions_); }

    // `body` after the using-declarations of the elementary functions it calls
    // (unqualified: a scalar type's own overloads are found by argument-dependent
    // lookup), which it collected in functions_.
    std::string with_usings(const std::string& body) {
        std::string s;
        for (const auto& f : functions_) s += (s.empty() ? "    " : " ") + std::string("using std::") + f + ";";
        functions_.clear();
        return s.empty() ? body : s + "\n" + body;
    }

    // detail::mass_matrix(q, p, arguments...), the shared M (code_plan.hpp).
    std::string mass_matrix_call() {
        std::string s = "detail::mass_matrix<Scalar>(q, p";
        for (const auto& a : plan_.shared_mass_matrix->arguments) s += ", " + expr(a);
        return s + ")";
    }

    // The namespace detail: the shared M (where emitted) and forward_dynamics_terms.
    std::string detail_text() {
        return "namespace detail {\n\n" + shared_mass_matrix_text() + forward_terms_text() + "}  // namespace detail\n\n";
    }

    // M(q) and h = H + G + D for forward_dynamics and forward_dynamics_derivatives.
    std::string forward_terms_text() {
        const FunctionPlan& f = plan_.forward_dynamics;
        const Program& p = f.best().program;
        std::string s = "/// M(q) and h = H(q, qd) + G(q) + D(qd), for forward_dynamics and\n"
                        "/// forward_dynamics_derivatives (" + comment_text(f.best().formulation) + ").\n"
                        "template <class Scalar>\n"
                        "inline void forward_dynamics_terms(const VectorT<Scalar>& q, const VectorT<Scalar>& qd, "
                        "const ParametersT<Scalar>& p,\n"
                        "                                   MatrixT<Scalar>& M, VectorT<Scalar>& h) {\n";
        std::string body = statements(p, ReadsQ | ReadsQd, f.best().calls_mass_matrix ? ReadsQ | ReadsP : 0);
        if (f.best().calls_mass_matrix) {
            body += "    M = " + mass_matrix_call() + ";\n";
            body += fill_vector("h", p.outputs, 0, false);
        } else {
            body += fill_matrix("M", p.outputs, 0, true, false);
            body += fill_vector("h", p.outputs, n_ * (n_ + 1) / 2, false);
        }
        return s + with_usings(body) + "}\n\n";
    }

    // The shared M as detail::mass_matrix, or nothing.
    std::string shared_mass_matrix_text() {
        if (!plan_.emits_shared_mass_matrix()) return "";
        const SharedMassMatrix& shared = *plan_.shared_mass_matrix;
        std::string s;
        s += "/// M(q) by the " + shared.formulation +
             ", run by mass_matrix, forward_dynamics and\n"
             "/// kinetic_energy; the sines and cosines it reads are computed by its callers.\n";
        const std::string opening = "inline MatrixT<Scalar> mass_matrix(";
        std::string signature = opening + "const VectorT<Scalar>& q, const ParametersT<Scalar>& p";
        for (const auto& a : shared.arguments) {
            const std::string arg = ", Scalar " + a.get_name();
            // Lines of at most 120 columns, continued under the opening parenthesis.
            const size_t line_start = signature.rfind('\n') == std::string::npos ? 0 : signature.rfind('\n') + 1;
            if (signature.size() - line_start + arg.size() > 116)
                signature += ",\n" + std::string(opening.size(), ' ') + arg.substr(2);
            else
                signature += arg;
        }
        s += "template <class Scalar>\n" + signature + ") {\n";
        s += "    // " + shared.formulation + ": " + operations_text(count_operations(shared.body)) + ".\n";
        for (const auto& a : shared.arguments) names_[a] = a.get_name();
        std::string body = statements(shared.body, ReadsQ, 0);
        body += fill_matrix("M", shared.body.outputs, 0, true);
        s += with_usings(body) + "    return M;\n}\n\n";
        return s;
    }

    static bool any_zero(const std::vector<ex>& es) {
        for (const auto& e : es)
            if (e.is_zero()) return true;
        return false;
    }

    // A matrix: `symmetric` means the outputs are the lower triangle, mirrored.
    std::string matrix_body(const FunctionPlan& f, const std::string& var, bool symmetric, int args) {
        std::string s = prologue(f, args);
        if (f.best().calls_mass_matrix) return s + "    return " + mass_matrix_call() + ";\n";
        s += fill_matrix(var, f.best().program.outputs, 0, symmetric);
        s += "    return " + var + ";\n";
        return s;
    }

    // `declare`: as a local variable (else `var` is the caller's).
    std::string fill_matrix(const std::string& var, const std::vector<ex>& outs, size_t first, bool symmetric,
                            bool declare = true) {
        std::vector<ex> entries(outs.begin() + first,
                                outs.begin() + first + (symmetric ? n_ * (n_ + 1) / 2 : n_ * n_));
        std::string s = declare ? "    MatrixT<Scalar> " + var + ";\n" : "";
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

    std::string fill_vector(const std::string& var, const std::vector<ex>& outs, size_t first, bool declare = true) {
        std::vector<ex> entries(outs.begin() + first, outs.begin() + first + n_);
        std::string s = declare ? "    VectorT<Scalar> " + var + ";\n" : "";
        if (any_zero(entries)) s += "    " + var + ".setZero();\n";
        for (int i = 0; i < n_; ++i)
            if (!entries[i].is_zero()) s += "    " + var + "[" + std::to_string(i) + "] = " + expr(entries[i]) + ";\n";
        return s;
    }

    std::string vector_body(const FunctionPlan& f, const std::string& var, int args) {
        std::string s = prologue(f, args);
        s += fill_vector(var, f.best().program.outputs, 0);
        s += "    return " + var + ";\n";
        return s;
    }

    // M and h by detail::forward_dynamics_terms, and M's Cholesky factor `L`.
    static std::string factorised_terms() {
        return "    MatrixT<Scalar> M;\n"
               "    VectorT<Scalar> h;\n"
               "    detail::forward_dynamics_terms<Scalar>(q, qd, p, M, h);\n"
               "    // M qdd = tau - h by the Cholesky factorisation M = L L' (fixed size: no heap).\n"
               "    const MatrixT<Scalar> L = detail::cholesky_factor<Scalar>(M);\n";
    }

    std::string forward_body(const FunctionPlan& f) {
        return comment(f) + factorised_terms() + "    return detail::cholesky_solve<Scalar>(L, tau - h);\n";
    }

    // dtau_dq and dtau_dqd, the outputs by columns (code_plan.hpp).
    std::string derivatives_body(const FunctionPlan& f) {
        if (plan_.inverse_dynamics_derivatives_in_pairs) return paired_derivatives_body(f);
        const std::vector<ex>& outs = f.best().program.outputs;
        std::string s = prologue(f, ReadsQ | ReadsQd | ReadsQdd);
        const char* names[2] = {"dtau_dq", "dtau_dqd"};
        for (int m = 0; m < 2; ++m) {
            const size_t first = static_cast<size_t>(m * n_ * n_);
            if (any_zero(std::vector<ex>(outs.begin() + first, outs.begin() + first + n_ * n_)))
                s += std::string("    ") + names[m] + ".setZero();\n";
            for (int k = 0; k < n_; ++k)
                for (int i = 0; i < n_; ++i) {
                    const ex& e = outs[first + static_cast<size_t>(k * n_ + i)];
                    if (!e.is_zero())
                        s += std::string("    ") + names[m] + "(" + std::to_string(i) + ", " + std::to_string(k) +
                             ") = " + expr(e) + ";\n";
                }
        }
        return s;
    }

    // The same two columns at a time: outputs [pair][row], each a pair whose lanes
    // are the columns of its directions.
    std::string paired_derivatives_body(const FunctionPlan& f) {
        const CodePlan::PairedDerivatives& paired = *plan_.inverse_dynamics_derivatives_in_pairs;
        const Candidate& c = paired.candidate;
        std::ostringstream head;
        head << "    // " << paired.formulation << ": " << operations_text(c.operations)
             << ", each on a pair of values (detail::lanes).\n";
        for (const Candidate& other : f.candidates)
            head << "    // (" << other.formulation << " would take " << operations_text(other.operations) << ".)\n";
        stats_.push_back({f.function, paired.formulation, c.operations, temporaries(c)});
        std::string s = head.str() + statements(c.program, ReadsQ | ReadsQd | ReadsQdd, 0);
        const std::vector<ex>& outs = c.program.outputs;
        size_t columns = 0;  // every entry written?
        for (const auto& [k1, k2] : paired.directions) columns += k2 >= 0 ? 2 : 1;
        bool complete = columns == static_cast<size_t>(2 * n_);
        for (const ex& e : outs) complete = complete && !e.is_zero();
        if (!complete) s += "    dtau_dq.setZero();\n    dtau_dqd.setZero();\n";
        const auto entry = [&](int k, int row) {
            return std::string(k < n_ ? "dtau_dq" : "dtau_dqd") + "(" + std::to_string(row) + ", " +
                   std::to_string(k < n_ ? k : k - n_) + ")";
        };
        for (size_t j = 0; j < paired.directions.size(); ++j) {
            const auto [k1, k2] = paired.directions[j];
            for (int row = 0; row < n_; ++row) {
                const ex& e = outs[j * static_cast<size_t>(n_) + static_cast<size_t>(row)];
                if (e.is_zero()) continue;
                const bool named = GiNaC::is_a<GiNaC::symbol>(e) && pairs_.count(e);
                const std::string value = named ? names_with_temps_.at(e) : "dtau_pair";
                const std::string indent = named ? "    " : "        ";
                if (!named)
                    s += "    {\n        const detail::lanes<Scalar> dtau_pair = " +
                         pair_expression(e, names_with_temps_, pairs_) + ";\n";
                s += indent + entry(k1, row) + " = " + value + ".lo();\n";
                if (k2 >= 0) s += indent + entry(k2, row) + " = " + value + ".hi();\n";
                if (!named) s += "    }\n";
            }
        }
        return s;
    }

    std::string forward_derivatives_body() {
        const Candidate& fd = plan_.forward_dynamics.best();
        const Candidate& dtau = plan_.inverse_dynamics_derivatives_in_pairs
                                    ? plan_.inverse_dynamics_derivatives_in_pairs->candidate
                                    : plan_.inverse_dynamics_derivatives.best();
        OperationCount ops = fd.operations;  // as the code runs them: the header's own dtau
        ops += dtau.operations;
        const std::string formulation = "M and H + G + D as forward_dynamics, one Cholesky factorisation, "
                                        "inverse_dynamics_derivatives at the solved qdd";
        stats_.push_back({"forward_dynamics_derivatives", formulation, ops, temporaries(fd) + temporaries(dtau)});
        std::string s = "    // M and H + G + D as forward_dynamics (detail::forward_dynamics_terms), one Cholesky\n"
                        "    // factorisation, inverse_dynamics_derivatives at the solved qdd: " + operations_text(ops) + "\n"
                        "    // (the factorisation and its solves not counted).\n";
        s += factorised_terms();
        s += "    const VectorT<Scalar> qdd = detail::cholesky_solve<Scalar>(L, tau - h);\n";
        s += "    MatrixT<Scalar> dtau_dq, dtau_dqd;\n";
        s += "    inverse_dynamics_derivatives<Scalar>(q, qd, qdd, dtau_dq, dtau_dqd, p);\n";
        s += "    // qdd = M^-1 (tau - h(q, qd)): d qdd = -M^-1 d tau(q, qd, qdd) at the solved qdd.\n";
        s += "    detail::inverse_from_cholesky<Scalar>(L, dqdd_dtau);\n";
        s += "    detail::negated_product<Scalar>(dqdd_dtau, dtau_dq, dqdd_dq);\n";
        s += "    detail::negated_product<Scalar>(dqdd_dtau, dtau_dqd, dqdd_dqd);\n";
        return s;
    }

    std::string scalar_body(const FunctionPlan& f, int args) {
        std::string s = prologue(f, args, ReadsQ | ReadsQd | ReadsP);
        if (f.best().calls_mass_matrix) {  // kinetic_energy: 1/2 qd' M qd over M's entries
            s += "    const MatrixT<Scalar> M = " + mass_matrix_call() + ";\n";
            const SharedMassMatrix& shared = *plan_.shared_mass_matrix;
            for (int i = 0, k = 0; i < n_; ++i)
                for (int j = 0; j <= i; ++j, ++k)
                    if (!shared.entries[static_cast<size_t>(k)].is_zero())
                        names_with_temps_[shared.entries[static_cast<size_t>(k)]] =
                            "M(" + std::to_string(i) + ", " + std::to_string(j) + ")";
        }
        s += "    return " + expr(f.best().program.outputs[0]) + ";\n";
        return s;
    }

    // `var` (a rows × cols Eigen `type`) filled from `entries` by rows; zeros skipped.
    std::string fill_entries(const std::string& type, const std::string& var, int rows, int cols,
                             const std::vector<ex>& entries) {
        std::string s = "    " + type + " " + var + ";\n";
        if (any_zero(entries)) s += "    " + var + ".setZero();\n";
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < cols; ++c) {
                const ex& e = entries[static_cast<size_t>(r * cols + c)];
                if (e.is_zero()) continue;
                const std::string at = cols == 1 ? "[" + std::to_string(r) + "]"
                                                 : "(" + std::to_string(r) + ", " + std::to_string(c) + ")";
                s += "    " + var + at + " = " + expr(e) + ";\n";
            }
        return s;
    }

    // Every entry of `var` (rows × cols) from `entries` (by rows), in storage order
    // (column by column): a zero column by setZero, a zero entry by Scalar(0), so
    // that no entry is written twice.
    std::string every_entry(const std::string& var, int rows, int cols, const std::vector<ex>& entries) {
        std::string s;
        for (int c = 0; c < cols; ++c) {
            bool zero = true;
            for (int r = 0; r < rows; ++r) zero = zero && entries[static_cast<size_t>(r * cols + c)].is_zero();
            if (zero) {
                s += "    " + var + ".col(" + std::to_string(c) + ").setZero();\n";
                continue;
            }
            for (int r = 0; r < rows; ++r) {
                const ex& e = entries[static_cast<size_t>(r * cols + c)];
                s += "    " + var + "(" + std::to_string(r) + ", " + std::to_string(c) + ") = " +
                     (e.is_zero() ? std::string("Scalar(0)") : expr(e)) + ";\n";
            }
        }
        return s;
    }

    // One frame function: detail::NAME_K per frame (its own straight-line program),
    // and the cases of the public NAME's switch over the frames.
    struct FrameFunction {
        std::string name, type, signature, call;
        int args;
        Program FramePrograms::*program;
        std::function<std::vector<ex>(const std::vector<ex>&)> entries;  // a frame's outputs -> entries by rows
        int rows, cols;
    };

    void frame_function(const FrameFunction& f, std::string& detail, std::string& cases) {
        const auto& frames = plan_.kinematics.frames;
        long temporaries = 0;
        for (size_t k = 0; k < frames.size(); ++k) {
            const Program& program = frames[k].*f.program;
            const std::string name = f.name + "_" + std::to_string(k);
            detail += "/// " + f.name + " of frame " + std::to_string(k) + ", '" + frames[k].name + "'.\n";
            detail += "template <class Scalar>\ninline " + f.type + " " + name + "(" + f.signature + ") {\n";
            std::string body = "    // " + operations_text(count_operations(program)) + ".\n";
            body += statements(program, f.args, 0);
            body += fill_entries(f.type, "X", f.rows, f.cols, f.entries(program.outputs));
            detail += with_usings(body) + "    return X;\n}\n\n";
            cases += "        case " + std::to_string(k) + ": return detail::" + name + "<Scalar>(" + f.call + ");  // " +
                     frames[k].name + "\n";
            temporaries += static_cast<long>(program.temps.size());
        }
        stats_.push_back({f.name, "per frame, " + std::to_string(frames.size()) + " frames together",
                          operations_of(frames, f.program), temporaries});
    }

    // The body of the function that gives every frame's f at once into the array
    // `var` (frame k: var[k]), from `program` (every frame's outputs in frame order,
    // `per_frame` each, as f's programs give them).
    std::string all_frames_body(const FrameFunction& f, const std::string& name, const AllFrames& all,
                                const std::string& var, size_t per_frame) {
        const auto& frames = plan_.kinematics.frames;
        const Program& program = all.program;
        std::string s = "    // " + all.formulation + ": " + operations_text(count_operations(program)) + ".\n";
        s += "    // (" + all.other_formulation + " would take " + operations_text(all.other_operations) + ".)\n";
        s += statements(program, f.args, 0);
        for (size_t k = 0; k < frames.size(); ++k) {
            const std::vector<ex> outputs(program.outputs.begin() + static_cast<long>(k * per_frame),
                                          program.outputs.begin() + static_cast<long>((k + 1) * per_frame));
            s += "    // " + std::to_string(k) + ": " + comment_text(frames[k].name) + "\n";
            s += every_entry(var + "[" + std::to_string(k) + "]", f.rows, f.cols, f.entries(outputs));
        }
        stats_.push_back({name, all.formulation + ", all " + std::to_string(frames.size()) + " frames in one program",
                          count_operations(program), static_cast<long>(program.temps.size())});
        return with_usings(s);
    }

    void kinematics(std::map<std::string, std::string>& v) {
        const KinematicsPlan& kin = plan_.kinematics;
        v["n_links"] = std::to_string(kin.n_links);
        v["n_frames"] = std::to_string(kin.frames.size());
        std::string names;
        for (const auto& f : kin.frames) names += (names.empty() ? "\"" : ", \"") + f.name + "\"";
        v["frame_names"] = "{" + names + "}";
        std::string detail = "namespace detail {\n\n";
        const std::string q_p = "const VectorT<Scalar>& q, const ParametersT<Scalar>& p";
        const FrameFunction pose{"frame_pose", "Eigen::Matrix<Scalar, 4, 4>", q_p, "q, p", ReadsQ,
                                 &FramePrograms::pose,
                                 [](const std::vector<ex>& out) {
                                     std::vector<ex> e;
                                     for (int r = 0; r < 3; ++r) {
                                         for (int c = 0; c < 3; ++c) e.push_back(out[static_cast<size_t>(3 * r + c)]);
                                         e.push_back(out[static_cast<size_t>(9 + r)]);
                                     }
                                     e.insert(e.end(), {ex(0), ex(0), ex(0), ex(1)});
                                     return e;
                                 },
                                 4, 4};
        const int n = n_;
        const FrameFunction jacobian{"frame_jacobian", "Eigen::Matrix<Scalar, 6, dof>", q_p, "q, p", ReadsQ,
                                     &FramePrograms::jacobian,
                                     [n](const std::vector<ex>& out) {
                                         std::vector<ex> e;  // the program gives columns
                                         for (int r = 0; r < 6; ++r)
                                             for (int c = 0; c < n; ++c) e.push_back(out[static_cast<size_t>(6 * c + r)]);
                                         return e;
                                     },
                                     6, n_};
        const FrameFunction jdot{"frame_jacobian_dot_qd", "Eigen::Matrix<Scalar, 6, 1>",
                                 "const VectorT<Scalar>& q, const VectorT<Scalar>& qd, const ParametersT<Scalar>& p",
                                 "q, qd, p", ReadsQ | ReadsQd,
                                 &FramePrograms::jacobian_dot_qd, [](const std::vector<ex>& out) { return out; }, 6, 1};
        std::string pose_cases, jacobian_cases, jdot_cases;
        frame_function(pose, detail, pose_cases);
        frame_function(jacobian, detail, jacobian_cases);
        frame_function(jdot, detail, jdot_cases);
        v["kinematics_detail"] = detail + "}  // namespace detail\n\n";
        v["frame_pose_cases"] = pose_cases;
        v["frame_jacobian_cases"] = jacobian_cases;
        v["frame_jacobian_dot_qd_cases"] = jdot_cases;
        v["frame_poses"] = all_frames_body(pose, "frame_poses", kin.all_poses, "X", 12);
        v["frame_jacobians"] = all_frames_body(jacobian, "frame_jacobians", kin.all_jacobians, "J", static_cast<size_t>(6 * n_));

        if (kin.center_of_mass) {
            std::string s = statements(*kin.center_of_mass, ReadsQ, 0);
            s += fill_entries("Eigen::Matrix<Scalar, 3, 1>", "c", 3, 1, kin.center_of_mass->outputs);
            v["center_of_mass"] = with_usings(s) + "    return c;\n";
            stats_.push_back({"center_of_mass", "sum of m_i c_i / sum of m_i", count_operations(*kin.center_of_mass),
                              static_cast<long>(kin.center_of_mass->temps.size())});
        } else {
            v["center_of_mass"] = "    (void)q;\n    (void)p;\n    // No link has mass.\n"
                                  "    return Eigen::Matrix<Scalar, 3, 1>::Constant(Scalar(std::numeric_limits<double>::quiet_NaN()));\n";
        }

        for (size_t i = 0; i < kin.wrench_inputs.size(); ++i)
            names_[kin.wrench_inputs[i]] = "f_ext(" + std::to_string(i % 6) + ", " + std::to_string(i / 6) + ")";
        const Program& w = kin.wrench_forces;
        std::string s = statements(w, ReadsQ | ReadsQd | ReadsQdd, ReadsQ | ReadsQd | ReadsQdd | ReadsP);
        bool reads_wrenches = false;
        for (const auto& in : kin.wrench_inputs) {
            for (const auto& e : w.definitions) reads_wrenches = reads_wrenches || e.has(in);
            for (const auto& e : w.outputs) reads_wrenches = reads_wrenches || e.has(in);
        }
        if (!reads_wrenches) s += "    (void)f_ext;\n";
        s += "    // sum_k J_k' f_k: " + operations_text(count_operations(w)) + ".\n";
        s += fill_entries("VectorT<Scalar>", "Q", n_, 1, w.outputs);
        v["inverse_dynamics_wrenches"] = with_usings(s) + "    return inverse_dynamics<Scalar>(q, qd, qdd, p) - Q;\n";
        stats_.push_back({"inverse_dynamics (wrenches)", "sum_k J_k' f_k after inverse_dynamics", count_operations(w),
                          static_cast<long>(w.temps.size())});
    }

    // A braced list of string literals, on lines of at most 120 columns.
    static std::string string_list(const std::vector<std::string>& items) {
        std::string one;
        for (const auto& i : items) one += (one.empty() ? "" : ", ") + string_literal(i, CodeLanguage::Cpp);
        if (one.size() < 60) return "{" + one + "}";
        std::string s = "{\n", line = "   ";
        for (const auto& i : items) {
            const std::string item = " " + string_literal(i, CodeLanguage::Cpp) + ",";
            if (line.size() + item.size() > 120 && line.size() > 3) {
                s += line + "\n";
                line = "   ";
            }
            line += item;
        }
        return s + line + "\n}";
    }

    // The body of a function returning one program's outputs as a rows × cols `type`.
    std::string program_body(const std::string& name, const std::string& formulation, const Program& program,
                             const std::string& type, int rows, int cols, int args) {
        std::string body = "    // " + formulation + ": " + operations_text(count_operations(program)) + ".\n";
        body += statements(program, args, 0);
        body += fill_entries(type, "X", rows, cols, program.outputs);
        stats_.push_back({name, formulation, count_operations(program), static_cast<long>(program.temps.size())});
        return with_usings(body) + "    return X;\n";
    }

    // With a regressor plan (--regressor): the standard parameters, the regressor and
    // the base parameters where available.
    std::string regressor() {
        if (!plan_.regressor) return "";
        const RegressorPlan& r = *plan_.regressor;
        const int n_standard = static_cast<int>(r.standard_names.size());
        const std::string loads_note =
            model_.loads.empty() ? "" : "\n///     - Q(q, p) (Q: the generalized forces of the model's loads)";
        std::map<std::string, std::string> v;
        v["n_standard"] = std::to_string(n_standard);
        v["standard_parameter_names"] = string_list(r.standard_names);
        v["loads_note"] = loads_note;
        v["standard_parameters"] = program_body("standard_parameters", "pi from the parameters", r.standard_values,
                                                "Eigen::Matrix<Scalar, n_standard, 1>", n_standard, 1, 0);
        v["regressor_body"] = program_body("regressor", r.Y_formulation, r.Y,
                                           "Eigen::Matrix<Scalar, dof, n_standard>", n_, n_standard,
                                           ReadsQ | ReadsQd | ReadsQdd);
        const int n_base = static_cast<int>(r.base_expressions.size());
        if (!r.has_base || n_base == 0) {
            v["base_regressor"] = "// No base parameters: " +
                                  comment_text(r.has_base ? "no parameter has an effect on tau" : r.base_unavailable) +
                                  "\n\n";
            return fill_template(regressor_template(), v);
        }
        std::map<std::string, std::string> b;
        b["n_base"] = std::to_string(n_base);
        std::string note;
        if (!r.assumptions.empty()) {
            note += ", assuming non-zero:";
            for (const auto& a : r.assumptions) note += " " + comment_text(a);
        }
        if (!r.base_exact) note += "\n/// (floating-point coefficients: the model holds floating-point numbers)";
        b["base_note"] = note;
        b["base_parameter_expressions"] = string_list(r.base_expressions);
        b["loads_note"] = loads_note;
        b["base_parameters"] = program_body("base_parameters", "pi_base from the parameters", r.base_values,
                                            "Eigen::Matrix<Scalar, n_base, 1>", n_base, 1, 0);
        b["base_regressor"] = program_body("base_regressor", "the base parameters' columns of the regressor: " + r.Y_base_formulation, r.Y_base,
                                           "Eigen::Matrix<Scalar, dof, n_base>", n_, n_base, ReadsQ | ReadsQd | ReadsQdd);
        v["base_regressor"] = fill_template(base_regressor_template(), b) + adaptive_regressor();
        return fill_template(regressor_template(), v);
    }

    // With --adaptive: Y_r(q, qd, qd_r, qdd_r) and its base columns.
    std::string adaptive_regressor() {
        const RegressorPlan& r = *plan_.regressor;
        if (!r.has_adaptive) return "";
        for (int i = 0; i < n_; ++i) {
            names_[r.qd_r[static_cast<size_t>(i)]] = "qd_r[" + std::to_string(i) + "]";
            names_[r.qdd_r[static_cast<size_t>(i)]] = "qdd_r[" + std::to_string(i) + "]";
        }
        std::map<std::string, std::string> v;
        const int n_standard = static_cast<int>(r.standard_names.size());
        const int n_base = static_cast<int>(r.base_expressions.size());
        const std::string reads = "    (void)qd_r;\n    (void)qdd_r;\n";
        v["adaptive_regressor"] = reads + program_body("adaptive_regressor", r.Y_adaptive_formulation, r.Y_adaptive,
                                                       "Eigen::Matrix<Scalar, dof, n_standard>", n_, n_standard,
                                                       ReadsQ | ReadsQd);
        v["adaptive_base_regressor"] = reads + program_body("adaptive_base_regressor",
                                                            "the base parameters' columns of adaptive_regressor: " +
                                                                r.Y_base_adaptive_formulation,
                                                            r.Y_base_adaptive, "Eigen::Matrix<Scalar, dof, n_base>", n_,
                                                            n_base, ReadsQ | ReadsQd);
        return fill_template(adaptive_regressor_template(), v);
    }

    const CodePlan& plan_;
    const Model& model_;
    const int n_;
    std::set<std::string> functions_;  // the elementary functions called since the last with_usings
    StraightLineCode code_;            // the statements, in cpp_style (before: functions_)
    SymbolNames& names_;               // code_'s: the coordinates, parameters and the names added here
    SymbolNames names_with_temps_;     // and the temporaries of the last statements()
    GiNaC::exset pairs_;               // the temporaries of the last statements() that hold pairs
    CanonicalOrder order_;
    std::vector<CppFunctionStats> stats_;
};

}  // namespace

CppCode emit_cpp(const CodePlan& plan) { return Emitter(plan).run(); }

}  // namespace eomgen
