#include "emitters/python_emitter.hpp"

#include <set>

#include "emitters/straight_line_code.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

// Python's keywords and builtins (a local of a builtin's name would hide it) and the
// module's own names.
const std::set<std::string> kPythonNames = {
    "False", "None", "True", "and", "as", "assert", "async", "await", "break", "class", "continue", "def", "del",
    "elif", "else", "except", "finally", "for", "from", "global", "if", "import", "in", "is", "lambda",
    "nonlocal", "not", "or", "pass", "raise", "return", "try", "while", "with", "yield", "match", "case", "type",
    "abs", "all", "any", "bool", "dict", "float", "int", "len", "list", "map", "max", "min", "object", "pow",
    "print", "range", "round", "set", "sorted", "str", "sum", "tuple", "zip", "iter", "next", "id", "input",
    "open", "hash", "format", "super", "vars", "dir", "eval", "exec", "compile", "globals", "locals", "getattr",
    "setattr", "hasattr", "delattr", "isinstance", "issubclass", "callable", "repr", "slice", "complex", "divmod",
    "filter", "reversed", "enumerate", "frozenset", "property", "staticmethod", "classmethod", "chr", "ord",
    "bin", "hex", "oct", "bytes", "bytearray", "memoryview", "ascii", "breakpoint", "help", "ValueError",
    "KeyError", "TypeError", "Exception", "NotImplemented", "Ellipsis", "np", "numpy", "math",
    "q", "qd", "qdd", "tau", "p", "M", "H", "G", "C", "T", "V", "h", "DOF", "COORDINATES",
    "DEFAULT_PARAMETERS", "mass_matrix", "bias", "gravity", "coriolis", "inverse_dynamics", "forward_dynamics",
    "kinetic_energy", "potential_energy", "default_parameters"};

std::string quoted(const std::string& s) { return string_literal(s, CodeLanguage::Python); }

CodeStyle python_style() {
    CodeStyle style;
    style.expression.language = "Python";
    style.expression.call = [](const std::string& name, const std::string& args) {
        return "_math." + (name == "abs" ? std::string("fabs") : name) + "(" + args + ")";
    };
    style.expression.sign = [](const std::string& x) { return "(float((" + x + ") > 0) - float((" + x + ") < 0))"; };
    style.indent = "    ";
    style.comment = "#";
    style.reserved = kPythonNames;
    // Names with a leading underscore are the module's own (_np, _math, _parameters).
    style.valid = [](const std::string& name) { return !name.empty() && name[0] != '_'; };
    style.element = [](const std::string& array, int i) { return array + "[" + std::to_string(i) + "]"; };
    style.parameter = [](const std::string& field) { return "p[" + quoted(field) + "]"; };
    style.define = [](const std::string& name, const std::string& value) { return name + " = " + value; };
    return style;
}

class PythonEmitter {
public:
    explicit PythonEmitter(const CodePlan& plan) : plan_(plan), n_(plan.model.dof()), code_(plan.model, python_style()) {
        forms_.zero_vector = [](int n) { return "_np.zeros(" + std::to_string(n) + ")"; };
        forms_.zero_matrix = [](int n) { return "_np.zeros((" + std::to_string(n) + ", " + std::to_string(n) + "))"; };
        forms_.element = [](const std::string& var, int i, int j, bool vector) {
            return var + "[" + std::to_string(i) + (vector ? "" : ", " + std::to_string(j)) + "]";
        };
        forms_.solve = "_np.linalg.solve(M, _np.asarray(tau, dtype=float) - h)";
        forms_.scalar = [](const std::string& x) { return "float(" + x + ")"; };
        forms_.finish = [](const std::string& result, const std::string& value) {
            return "return " + (value.empty() ? result : value);
        };
    }

    std::string run() {
        std::string s;
        std::vector<std::string> about = {
            "Python 3 and NumPy: q, qd, qdd, tau are sequences of DOF numbers (NumPy arrays, lists); p is a",
            "dict of parameter values, those not given at their defaults (DEFAULT_PARAMETERS). Vectors and",
            "matrices are returned as NumPy arrays, energies as floats."};
        for (const auto& line : banner_lines(plan_, about)) s += line.empty() ? "#\n" : "# " + line + "\n";
        s += "\nimport math as _math\n\nimport numpy as _np\n\n";
        s += "#: Number of generalized coordinates.\nDOF = " + std::to_string(n_) + "\n";
        s += "#: The coordinates, in the order of q.\nCOORDINATES = (";
        for (int i = 0; i < n_; ++i) s += quoted(plan_.model.coordinate(i).name) + (n_ == 1 ? "," : i + 1 < n_ ? ", " : "");
        s += ")\n";
        s += "#: The model's runtime parameters and their default values.\nDEFAULT_PARAMETERS = {\n";
        for (const auto& par : plan_.model.parameters) {
            s += "    " + quoted(par.name) + ": " + (par.value ? double_literal(*par.value, "Python") : "0.0") + ",";
            std::string doc = comment_text(par.doc);
            if (!par.value) doc += std::string(doc.empty() ? "" : "; ") + "no default in the model";
            if (!doc.empty()) s += "  # " + doc;
            s += "\n";
        }
        s += "}\n\n\n";
        s += "def default_parameters():\n    \"\"\"A new dict of the parameters at their default values.\"\"\"\n"
             "    return dict(DEFAULT_PARAMETERS)\n\n\n";
        s += "def _parameters(p):\n"
             "    if p is None:\n        return DEFAULT_PARAMETERS\n"
             "    unknown = sorted(set(p) - set(DEFAULT_PARAMETERS))\n"
             "    if unknown:\n        raise KeyError(\"unknown parameters: \" + \", \".join(map(str, unknown)))\n"
             "    merged = dict(DEFAULT_PARAMETERS)\n    merged.update(p)\n    return merged\n";
        for (const FunctionSpec& f : function_specs(plan_)) s += "\n\n" + function(f);
        return s;
    }

private:
    std::string function(const FunctionSpec& f) {
        const Program program = complete_program(plan_, *f.plan, f.plan->best());
        std::string s = "def " + f.plan->function + "(";
        for (const auto& a : f.arguments) s += a + ", ";
        s += "p=None):\n    \"\"\"" + f.doc;
        if (f.shape == Shape::Vector || f.shape == Shape::ForwardDynamics) s += " (an array of DOF)";
        if (f.shape == Shape::Matrix || f.shape == Shape::SymmetricMatrix) s += " (DOF x DOF)";
        s += ".\"\"\"\n    p = _parameters(p)\n";
        s += code_.derivation_comment(*f.plan, true);
        const StraightLineCode::Statements st = code_.statements(program);
        s += st.locals + st.temporaries;
        return s + code_.array_result(f, program, st, forms_);
    }

    const CodePlan& plan_;
    const int n_;
    StraightLineCode code_;
    ArrayForms forms_;
};

}  // namespace

std::string emit_python(const CodePlan& plan) { return PythonEmitter(plan).run(); }

}  // namespace eomgen
