#include "emitters/cpp_emitter.hpp"

#include <array>
#include <functional>
#include <cctype>
#include <set>
#include <sstream>

#include "emitters/cpp_expression.hpp"
#include "emitters/straight_line_code.hpp"
#include "emitters/templates.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

// Names the generated code declares itself; a coordinate with one of these names
// is read as q[i] instead of getting a local variable of its own name.
const std::set<std::string> kReserved = {
    "q", "qd", "qdd", "tau", "p", "M", "H", "G", "C", "h", "T", "V", "llt", "dof", "Vector", "Matrix",
    "Parameters", "Scalar", "VectorT", "MatrixT", "ParametersT", "Eigen", "std", "detail", "mass_matrix", "bias", "gravity", "coriolis", "inverse_dynamics",
    "forward_dynamics", "kinetic_energy", "potential_energy", "auto", "break", "case", "char", "const",
    "continue", "default", "do", "double", "else", "enum", "extern", "float", "for", "goto", "if", "inline",
    "int", "long", "register", "return", "short", "signed", "sizeof", "static", "struct", "switch", "typedef",
    "union", "unsigned", "void", "volatile", "while", "class", "delete", "new", "this", "template", "typename",
    "namespace", "using", "operator", "private", "public", "protected", "virtual", "friend", "true", "false",
    "try", "catch", "throw", "bool", "and", "or", "not", "xor",
    // the elementary functions, declared in the bodies with `using std::NAME;`
    "sin", "cos", "tan", "sqrt", "exp", "log", "pow", "abs", "tanh", "sinh", "cosh", "asin", "acos", "atan", "atan2"};

// `functions` collects the elementary functions called (for the using-declarations).
CodeStyle cpp_style(std::set<std::string>* functions) {
    CodeStyle style;
    style.expression = cpp_syntax(functions);
    style.indent = "    ";
    style.comment = "//";
    style.reserved = kReserved;
    style.element = [](const std::string& array, int i) { return array + "[" + std::to_string(i) + "]"; };
    style.parameter = [](const std::string& name) { return "p." + name; };
    style.define = [](const std::string& name, const std::string& value) { return "const Scalar " + name + " = " + value + ";"; };
    style.end_of_statement = ";";
    return style;
}

class Emitter {
public:
    explicit Emitter(const CodePlan& plan)
        : plan_(plan), model_(plan.model), n_(plan.model.dof()), code_(plan.model, cpp_style(&functions_)) {}

    CppCode run() {
        std::map<std::string, std::string> v;
        v["version"] = EOMGEN_VERSION;
        v["model_file"] = plan_.model_file;
        v["title"] = one_line(model_.title.empty() ? model_.name : model_.title + " (" + model_.name + ")");
        std::string coords;
        for (int i = 0; i < n_; ++i) coords += (i ? ", " : "") + model_.coordinate(i).name;
        v["coordinates"] = coords.empty() ? "none" : coords;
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
            std::string doc = one_line(par.doc);
            if (!par.value) doc += std::string(doc.empty() ? "" : "; ") + "no default in the model";
            if (!doc.empty()) s += "  ///< " + doc;
            s += "\n";
        }
        return s;
    }

    // The comment on the derivation used and the statements of its program.
    std::string prologue(const FunctionPlan& f, int args, int passed = ReadsQ | ReadsP) {
        const Candidate& c = f.best();
        long temporaries = static_cast<long>(c.program.temps.size());
        if (c.calls_mass_matrix) temporaries += static_cast<long>(plan_.shared_mass_matrix->body.temps.size());
        stats_.push_back({f.function, c.formulation, c.operations, temporaries});
        return code_.derivation_comment(f) + statements(c.program, args, c.calls_mass_matrix ? passed : 0);
    }

    // (void) for the arguments in `args` that neither `p` nor a call (`passed`)
    // reads, the local copies of the coordinates `p` reads, and the temporaries.
    std::string statements(const Program& p, int args, int passed) {
        StraightLineCode::Statements st = code_.statements(p, passed);
        std::string s;
        if ((args & ReadsQ) && !(st.reads & ReadsQ)) s += "    (void)q;\n";
        if ((args & ReadsQd) && !(st.reads & ReadsQd)) s += "    (void)qd;\n";
        if ((args & ReadsQdd) && !(st.reads & ReadsQdd)) s += "    (void)qdd;\n";
        if (!(st.reads & ReadsP)) s += "    (void)p;\n";
        names_with_temps_ = std::move(st.names);
        return s + st.locals + st.temporaries;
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

    // The namespace detail with the shared M, or nothing.
    std::string detail_text() {
        if (!plan_.emits_shared_mass_matrix()) return "";
        const SharedMassMatrix& shared = *plan_.shared_mass_matrix;
        std::string s = "namespace detail {\n\n";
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
        for (const auto& a : shared.arguments) code_.names()[a] = a.get_name();
        std::string body = statements(shared.body, ReadsQ, 0);
        body += fill_matrix("M", shared.body.outputs, 0, true);
        s += with_usings(body) + "    return M;\n}\n\n}  // namespace detail\n\n";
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

    std::string fill_matrix(const std::string& var, const std::vector<ex>& outs, size_t first, bool symmetric) {
        std::vector<ex> entries(outs.begin() + first,
                                outs.begin() + first + (symmetric ? n_ * (n_ + 1) / 2 : n_ * n_));
        std::string s = "    MatrixT<Scalar> " + var + ";\n";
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

    std::string fill_vector(const std::string& var, const std::vector<ex>& outs, size_t first) {
        std::vector<ex> entries(outs.begin() + first, outs.begin() + first + n_);
        std::string s = "    VectorT<Scalar> " + var + ";\n";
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

    std::string forward_body(const FunctionPlan& f) {
        const Program& p = f.best().program;
        std::string s = prologue(f, ReadsQ | ReadsQd);
        if (f.best().calls_mass_matrix) {
            s += "    const MatrixT<Scalar> M = " + mass_matrix_call() + ";\n";
            s += fill_vector("h", p.outputs, 0);
        } else {
            s += fill_matrix("M", p.outputs, 0, true);
            s += fill_vector("h", p.outputs, n_ * (n_ + 1) / 2);
        }
        s += "    // M qdd = tau - h by the Cholesky factorisation M = L L' (fixed size: no heap).\n";
        s += "    const Eigen::LLT<MatrixT<Scalar>> llt(M);\n";
        s += "    return llt.solve(tau - h);\n";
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

    const CodePlan& plan_;
    const Model& model_;
    const int n_;
    std::set<std::string> functions_;  // the elementary functions called since the last with_usings
    StraightLineCode code_;
    SymbolNames names_with_temps_;
    std::vector<CppFunctionStats> stats_;
};

}  // namespace

CppCode emit_cpp(const CodePlan& plan) { return Emitter(plan).run(); }

}  // namespace eomgen
