#include "emitters/c_emitter.hpp"

#include <algorithm>
#include <set>

#include "emitters/straight_line_code.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

// C99's keywords (those of C++ are refused in models already, model/cpp_names.hpp).
const std::set<std::string> kCKeywords = {
    "auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else", "enum", "extern",
    "float", "for", "goto", "if", "inline", "int", "long", "register", "restrict", "return", "short", "signed",
    "sizeof", "static", "struct", "switch", "typedef", "union", "unsigned", "void", "volatile", "while", "_Bool",
    "_Complex", "_Imaginary"};

// <math.h>'s functions the code calls (a local of that name would hide them) and
// the names the header's functions use themselves.
const std::set<std::string> kCNames = {
    "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp", "log", "sqrt", "pow",
    "fabs", "q", "qd", "qdd", "tau", "p", "M", "H", "G", "C", "T", "V", "L", "h", "i_", "j_", "k_", "s_", "d_"};

CodeStyle c_style(const std::string& prefix) {
    CodeStyle style;
    style.expression.language = "C";
    style.expression.call = [](const std::string& name, const std::string& args) {
        return (name == "abs" ? std::string("fabs") : name) + "(" + args + ")";
    };
    style.expression.sign = [](const std::string& x) {
        return "((double)((" + x + ") > 0) - (double)((" + x + ") < 0))";
    };
    style.indent = "    ";
    style.comment = "//";
    style.reserved = kCKeywords;
    style.reserved.insert(kCNames.begin(), kCNames.end());
    style.valid = [prefix](const std::string& name) { return name.rfind(prefix + "_", 0) != 0; };
    style.element = [](const std::string& array, int i) { return array + "[" + std::to_string(i) + "]"; };
    style.parameter = [](const std::string& field) { return "p->" + field; };
    style.define = [](const std::string& name, const std::string& value) { return "const double " + name + " = " + value + ";"; };
    style.end_of_statement = ";";
    return style;
}

class CEmitter {
public:
    explicit CEmitter(const CodePlan& plan)
        : plan_(plan),
          n_(plan.model.dof()),
          name_(plan.model.name),
          code_(plan.model, c_style(plan.model.name),
                parameter_fields(plan.model, [](const std::string& s) { return !kCKeywords.count(s); })) {}

    std::string run() {
        std::string s;
        for (const auto& line : banner_lines(plan_, {"C99 and <math.h> only: no heap allocation, no global state.",
                                                     "Vectors are arrays of dof doubles, matrices arrays of dof*dof "
                                                     "doubles by rows (M[i*dof + j])."}))
            s += line.empty() ? "//\n" : "// " + line + "\n";
        const std::string guard = name_ + "_eomgen_h";
        s += "#ifndef " + guard + "\n#define " + guard + "\n\n#include <math.h>\n\n";
        s += "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n";
        s += "/** Number of generalized coordinates. */\nenum { " + name_ + "_dof = " + std::to_string(n_) + " };\n\n";
        s += parameters();
        for (const FunctionSpec& f : function_specs(plan_)) s += function(f);
        s += "#ifdef __cplusplus\n}\n#endif\n\n#endif\n";
        return s;
    }

private:
    std::string parameters() const {
        const Model& m = plan_.model;
        std::string s = "/** The model's runtime parameters; " + name_ + "_default_parameters() gives their defaults. */\n";
        s += "typedef struct " + name_ + "_parameters {\n";
        if (m.parameters.empty()) s += "    int no_parameters; /**< (every parameter is baked in) */\n";
        std::string defaults;
        for (size_t k = 0; k < m.parameters.size(); ++k) {
            const Parameter& par = m.parameters[k];
            const std::string& field = code_.fields()[k];
            std::string doc = par.doc;
            if (field != par.name) doc = "parameter '" + par.name + "'" + (doc.empty() ? "" : ": " + doc);
            if (!par.value) doc += std::string(doc.empty() ? "" : "; ") + "no default in the model";
            s += "    double " + field + ";";
            if (!doc.empty()) s += " /**< " + comment_text(doc) + " */";
            s += "\n";
            defaults += "    p." + field + " = " + (par.value ? double_literal(*par.value, "C") : std::string("0.0")) + ";\n";
        }
        s += "} " + name_ + "_parameters;\n\n";
        s += "/** The parameters at their default values. */\n";
        s += "static inline " + name_ + "_parameters " + name_ + "_default_parameters(void) {\n";
        s += "    " + name_ + "_parameters p;\n";
        if (m.parameters.empty()) s += "    p.no_parameters = 0;\n";
        s += defaults + "    return p;\n}\n\n";
        return s;
    }

    std::string function(const FunctionSpec& f) {
        const Program program = complete_program(plan_, *f.plan, f.plan->best());
        const bool scalar = f.shape == Shape::Scalar, fd = f.shape == Shape::ForwardDynamics;
        std::string doc = f.doc;
        if (f.shape == Shape::Vector) doc += ": " + f.result + "[dof]";
        if (f.shape == Shape::Matrix || f.shape == Shape::SymmetricMatrix) doc += ": " + f.result + "[dof*dof], by rows";
        if (fd) doc += ": qdd[dof]. Returns 0, or -1 (qdd unset) when M is not positive definite";
        std::string s = "/** " + comment_text(doc) + ". */\n";
        s += "static inline " + std::string(scalar ? "double " : fd ? "int " : "void ") + name_ + "_" + f.plan->function + "(";
        for (const auto& a : f.arguments) s += "const double " + a + "[], ";
        s += "const " + name_ + "_parameters* p" + (scalar ? "" : ", double " + f.result + "[]") + ") {\n";

        const StraightLineCode::Statements st = code_.statements(program);
        s += code_.derivation_comment(*f.plan, true);
        const int bits[] = {ReadsQ, ReadsQd, ReadsQdd};
        for (const auto& a : f.arguments) {
            const int bit = a == "q" ? bits[0] : a == "qd" ? bits[1] : a == "qdd" ? bits[2] : 0;
            if (bit && !(st.reads & bit)) s += "    (void)" + a + ";\n";
        }
        if (!(st.reads & ReadsP)) s += "    (void)p;\n";
        s += st.locals + st.temporaries;
        const std::string n = std::to_string(n_);
        if (scalar) return s + "    return " + code_.expression(program.outputs.at(0), st.names) + ";\n}\n\n";
        if (!fd) return s + entries(f.result, program.outputs, 0, f.shape, st.names) + "}\n\n";

        // Forward dynamics: M (its lower triangle, factored in place) and h = H + G + D.
        s += "    double L[" + std::to_string(n_ * n_) + "];  // M's lower triangle, then its Cholesky factor\n";
        s += "    double h[" + n + "];\n";
        s += entries("L", program.outputs, 0, Shape::SymmetricMatrix, st.names, false);
        s += entries("h", program.outputs, static_cast<size_t>(n_ * (n_ + 1) / 2), Shape::Vector, st.names);
        s += "    // M qdd = tau - h by the Cholesky factorisation M = L L' (fixed size: no heap).\n";
        s += "    int i_, j_, k_;\n";
        s += "    for (j_ = 0; j_ < " + n + "; ++j_) {\n";
        s += "        double d_ = L[j_*" + n + " + j_];\n";
        s += "        for (k_ = 0; k_ < j_; ++k_) d_ -= L[j_*" + n + " + k_]*L[j_*" + n + " + k_];\n";
        s += "        if (!(d_ > 0.0)) return -1;\n";
        s += "        d_ = sqrt(d_);\n";
        s += "        L[j_*" + n + " + j_] = d_;\n";
        s += "        for (i_ = j_ + 1; i_ < " + n + "; ++i_) {\n";
        s += "            double s_ = L[i_*" + n + " + j_];\n";
        s += "            for (k_ = 0; k_ < j_; ++k_) s_ -= L[i_*" + n + " + k_]*L[j_*" + n + " + k_];\n";
        s += "            L[i_*" + n + " + j_] = s_/d_;\n";
        s += "        }\n    }\n";
        s += "    for (i_ = 0; i_ < " + n + "; ++i_) {  // L y = tau - h\n";
        s += "        double s_ = tau[i_] - h[i_];\n";
        s += "        for (k_ = 0; k_ < i_; ++k_) s_ -= L[i_*" + n + " + k_]*qdd[k_];\n";
        s += "        qdd[i_] = s_/L[i_*" + n + " + i_];\n    }\n";
        s += "    for (i_ = " + std::to_string(n_ - 1) + "; i_ >= 0; --i_) {  // L' qdd = y\n";
        s += "        double s_ = qdd[i_];\n";
        s += "        for (k_ = i_ + 1; k_ < " + n + "; ++k_) s_ -= L[k_*" + n + " + i_]*qdd[k_];\n";
        s += "        qdd[i_] = s_/L[i_*" + n + " + i_];\n    }\n";
        s += "    return 0;\n}\n\n";
        return s;
    }

    // Assignments of every entry (zeros too); `mirror`: also the upper triangle.
    std::string entries(const std::string& var, const std::vector<ex>& outputs, size_t first, Shape shape,
                        const SymbolNames& names, bool mirror = true) const {
        auto at = [&](int i, int j) { return var + "[" + std::to_string(shape == Shape::Vector ? i : i * n_ + j) + "]"; };
        std::vector<Entry> all = result_entries(outputs, first, n_, shape);
        if (!mirror) all.erase(std::remove_if(all.begin(), all.end(), [](const Entry& e) { return e.mirror; }), all.end());
        return code_.assignments(all, at, names, true);
    }

    const CodePlan& plan_;
    const int n_;
    const std::string name_;
    StraightLineCode code_;
};

}  // namespace

std::string emit_c(const CodePlan& plan) { return CEmitter(plan).run(); }

}  // namespace eomgen
