#include "emitters/matlab_emitter.hpp"

#include <cctype>
#include <set>

#include "emitters/straight_line_code.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

// Keywords of MATLAB and of GNU Octave.
const std::set<std::string> kMatlabKeywords = {
    "break", "case", "catch", "classdef", "continue", "else", "elseif", "end", "for", "function", "global", "if",
    "otherwise", "parfor", "persistent", "return", "spmd", "switch", "try", "while", "do", "until",
    "unwind_protect", "unwind_protect_cleanup", "end_unwind_protect", "end_try_catch", "endfor", "endif",
    "endwhile", "endfunction", "endswitch", "endparfor", "endspmd", "enumeration", "events", "methods",
    "properties", "arguments"};

// Builtins the file calls or whose names a reader expects (i, j, pi, e, ...), and
// the file's own names.
const std::set<std::string> kMatlabNames = {
    "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp", "log", "sqrt", "abs",
    "sign", "power", "zeros", "nargin", "struct", "isempty", "isfield", "fieldnames", "numel", "error", "i", "j",
    "pi", "e", "eps", "Inf", "inf", "NaN", "nan", "NA", "true", "false", "ans", "q", "qd", "qdd", "tau", "p",
    "M", "H", "G", "C", "T", "V", "h", "eom", "with_defaults", "default_parameters", "mass_matrix", "bias",
    "gravity", "coriolis", "inverse_dynamics", "forward_dynamics", "kinetic_energy", "potential_energy"};

bool matlab_identifier(const std::string& name) {
    if (name.empty() || name.size() > 63 || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
    for (char c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    return !kMatlabKeywords.count(name);
}

std::string quoted(const std::string& s) { return string_literal(s, CodeLanguage::Matlab); }

CodeStyle matlab_style() {
    CodeStyle style;
    style.expression.language = "MATLAB";
    style.expression.call = [](const std::string& name, const std::string& args) {
        return (name == "pow" ? std::string("power") : name) + "(" + args + ")";
    };
    style.expression.sign = [](const std::string& x) { return "sign(" + x + ")"; };
    style.indent = "  ";
    style.comment = "%";
    style.reserved = kMatlabKeywords;
    style.reserved.insert(kMatlabNames.begin(), kMatlabNames.end());
    style.valid = matlab_identifier;
    style.element = [](const std::string& array, int i) { return array + "(" + std::to_string(i + 1) + ")"; };
    style.parameter = [](const std::string& field) { return "p." + field; };
    style.define = [](const std::string& name, const std::string& value) { return name + " = " + value + ";"; };
    style.end_of_statement = ";";
    return style;
}

class MatlabEmitter {
public:
    MatlabEmitter(const CodePlan& plan, std::string function_name)
        : plan_(plan), n_(plan.model.dof()), name_(std::move(function_name)),
          code_(plan.model, matlab_style(), parameter_fields(plan.model, matlab_identifier)) {
        forms_.zero_vector = [](int n) { return "zeros(" + std::to_string(n) + ", 1)"; };
        forms_.zero_matrix = [](int n) { return "zeros(" + std::to_string(n) + ", " + std::to_string(n) + ")"; };
        forms_.element = [](const std::string& var, int i, int j, bool vector) {
            return var + "(" + std::to_string(i + 1) + (vector ? "" : ", " + std::to_string(j + 1)) + ")";
        };
        forms_.solve = "M \\ (tau(:) - h)";
        forms_.finish = [](const std::string& result, const std::string& value) {
            return value.empty() ? std::string() : result + " = " + value + ";";
        };
    }

    std::string run() {
        const Model& m = plan_.model;
        std::string s = "function eom = " + name_ + "()\n";
        s += "%" + name_ + "  Equations of motion of " +
             comment_text(m.title.empty() ? m.name : m.title + " (" + m.name + ")") + ".\n";
        std::vector<std::string> about = {
            "",
            "eom = " + name_ + "() returns a struct of function handles (q, qd, qdd, tau: vectors of",
            "eom.dof numbers; p: optional struct of parameter values, defaults for the fields not given):",
            "  M = eom.mass_matrix(q, p)          H = eom.bias(q, qd, p)",
            "  G = eom.gravity(q, p)              C = eom.coriolis(q, qd, p)",
            "  tau = eom.inverse_dynamics(q, qd, qdd, p)",
            "  qdd = eom.forward_dynamics(q, qd, tau, p)",
            "  T = eom.kinetic_energy(q, qd, p)   V = eom.potential_energy(q, p)",
            "  p = eom.default_parameters()",
            "Vectors are returned as columns. Runs in MATLAB and GNU Octave."};
        for (const auto& line : banner_lines(plan_, about)) s += line.empty() ? "%\n" : "% " + line + "\n";
        s += "  eom = struct();\n  eom.dof = " + std::to_string(n_) + ";\n  eom.coordinates = {";
        for (int i = 0; i < n_; ++i) s += (i ? ", " : "") + quoted(m.coordinate(i).name);
        s += "};\n  eom.default_parameters = @default_parameters;\n";
        const std::vector<FunctionSpec> specs = function_specs(plan_);
        for (const FunctionSpec& f : specs) s += "  eom." + f.plan->function + " = @" + f.plan->function + ";\n";
        s += "end\n\n";
        s += "function p = default_parameters()\n  % The model's runtime parameters at their default values.\n";
        s += "  p = struct();\n";
        for (size_t k = 0; k < m.parameters.size(); ++k) {
            const Parameter& par = m.parameters[k];
            std::string doc = comment_text(par.doc);
            if (code_.fields()[k] != par.name) doc = "parameter '" + par.name + "'" + (doc.empty() ? "" : ": " + doc);
            if (!par.value) doc += std::string(doc.empty() ? "" : "; ") + "no default in the model";
            s += "  p." + code_.fields()[k] + " = " + (par.value ? double_literal(*par.value, "MATLAB") : "0.0") + ";";
            if (!doc.empty()) s += "  % " + doc;
            s += "\n";
        }
        s += "end\n\n";
        s += "function p = with_defaults(p)\n"
             "  % The defaults, with the fields of p in their place.\n"
             "  d = default_parameters();\n"
             "  if isempty(p)\n    p = d;\n    return;\n  end\n"
             "  names = fieldnames(p);\n"
             "  for k = 1:numel(names)\n"
             "    if ~isfield(d, names{k})\n"
             "      error('" + name_ + ":parameter', 'unknown parameter %s', names{k});\n"
             "    end\n"
             "    d.(names{k}) = p.(names{k});\n"
             "  end\n"
             "  p = d;\n"
             "end\n";
        for (const FunctionSpec& f : specs) s += "\n" + function(f);
        return s;
    }

private:
    std::string function(const FunctionSpec& f) {
        const Program program = complete_program(plan_, *f.plan, f.plan->best());
        std::string args;
        for (const auto& a : f.arguments) args += a + ", ";
        std::string s = "function " + f.result + " = " + f.plan->function + "(" + args + "p)\n";
        s += "  % " + f.doc + ".\n";
        s += "  if nargin < " + std::to_string(f.arguments.size() + 1) + "\n    p = [];\n  end\n";
        s += "  p = with_defaults(p);\n";
        s += code_.derivation_comment(*f.plan, true);
        const StraightLineCode::Statements st = code_.statements(program);
        s += st.locals + st.temporaries;
        return s + code_.array_result(f, program, st, forms_) + "end\n";
    }

    const CodePlan& plan_;
    const int n_;
    const std::string name_;
    StraightLineCode code_;
    ArrayForms forms_;
};

}  // namespace

std::string matlab_function_name_problem(const std::string& name) {
    if (!matlab_identifier(name))
        return "'" + name + "' is not a MATLAB function name (a letter, then letters, digits or '_', at most 63, not a keyword)";
    if (kMatlabNames.count(name)) return "'" + name + "' is a name the generated file uses itself";
    return "";
}

std::string emit_matlab(const CodePlan& plan, const std::string& function_name) {
    return MatlabEmitter(plan, function_name).run();
}

}  // namespace eomgen
