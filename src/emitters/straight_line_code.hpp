// What every code emitter (C++, C, Python, MATLAB/Octave) shares: the names of the
// coordinates, parameters and temporaries in the target language, and the
// statements of a straight-line program (planning/code_plan.hpp) — the local
// copies of the coordinates it reads, then its temporaries under the comments of
// the recursion's stages — and the comment that says which derivation was chosen.
// A target is described by a CodeStyle; its emitter prints the frame around this.
#pragma once

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "emitters/code_text.hpp"
#include "emitters/expression_printer.hpp"
#include "model/model.hpp"
#include "planning/code_plan.hpp"
#include "simplification/cse.hpp"

namespace eomgen {

/// How a target language writes a straight-line program.
struct CodeStyle {
    ExpressionSyntax expression;
    std::string indent;   // of a statement in a function body
    std::string comment;  // starts a line comment: "//", "#", "%"
    /// Identifiers a local variable may not take: the language's keywords, the
    /// builtins the code calls or could shadow, and the names the frame uses itself.
    std::set<std::string> reserved;
    /// Whether `name` is an identifier of the language (besides not being reserved).
    std::function<bool(const std::string& name)> valid = [](const std::string&) { return true; };
    /// An element of an argument array: "q[0]", "q(1)".
    std::function<std::string(const std::string& array, int index)> element;
    /// A parameter's value, by its field name (parameter_fields): "p.m1", "p->m1", "p[\"m1\"]".
    std::function<std::string(const std::string& field)> parameter;
    /// The statement defining a local: "const double x0 = ...;", "x0 = ...".
    std::function<std::string(const std::string& name, const std::string& value)> define;
    /// Ends an assignment statement: ";" or "".
    std::string end_of_statement;
};

/// The arguments a program reads.
enum ReadsArgument { ReadsQ = 1, ReadsQd = 2, ReadsQdd = 4, ReadsP = 8 };

/// A name from `wanted` that `usable` accepts and `taken` does not hold: `wanted`
/// itself, else with "_" appended (up to four), else numbered (`wanted_1`, shortened
/// where needed, or `t_1`). Ends by construction; throws std::logic_error only where
/// `usable` accepts none of these names.
std::string fresh_name(const std::string& wanted, const std::function<bool(const std::string&)>& usable,
                       const std::function<bool(const std::string&)>& taken);

/// "12 mul, 5 add, 1 div, 4 calls".
std::string operations_text(const OperationCount& c);

/// Field names of the model's parameters in a target (model order): each name
/// itself where `usable` accepts it, else with "p" put before it when it does not
/// start with a letter, made usable and unlike the others by fresh_name.
std::vector<std::string> parameter_fields(const Model& model, const std::function<bool(const std::string&)>& usable);

/// The functions of the generated code (docs/generated-api.md), in its order, as
/// the emitters that print every function on its own (C, Python, MATLAB) walk them.
enum class Shape { SymmetricMatrix, Matrix, Vector, Scalar, ForwardDynamics };
struct FunctionSpec {
    const FunctionPlan* plan;
    std::vector<std::string> arguments;  // "q", "qd", "qdd" or "tau" (besides p)
    std::string result;                  // "M", "H", "G", "C", "tau", "qdd", "T", "V"
    Shape shape;
    std::string doc;  // one line: "M(q), the mass matrix"
};
std::vector<FunctionSpec> function_specs(const CodePlan& plan);

/// An entry of a matrix or vector result and its value; `mirror`: to be copied
/// from the entry (column, row), which has the same value.
struct Entry {
    int row = 0, column = 0;
    GiNaC::ex value;
    bool mirror = false;
};
/// The entries of a result whose values are `outputs` from `first` on: a vector of
/// n (column 0), an n x n matrix by rows, or (symmetric) its lower triangle by rows
/// with the upper entries mirrors, listed after all the others.
std::vector<Entry> result_entries(const std::vector<GiNaC::ex>& outputs, size_t first, int n, Shape shape);

/// The banner of a generated file, as lines without the comment marker: where it
/// comes from (do not edit), the equations, the coordinates and baked parameters,
/// then `about` (what the file needs and holds).
std::vector<std::string> banner_lines(const CodePlan& plan, const std::vector<std::string>& about);

/// How a language with array values (Python with NumPy, MATLAB) makes a function's
/// result: arrays start as zeros, the nonzero entries are assigned.
struct ArrayForms {
    std::function<std::string(int n)> zero_vector, zero_matrix;     // "_np.zeros(2)"
    std::function<std::string(const std::string& var, int i, int j, bool vector)> element;  // "M[0, 1]"
    std::string solve;  // qdd from the arrays M and h (and the argument tau)
    /// A scalar result's value from its expression: "float(x)".
    std::function<std::string(const std::string& value)> scalar = [](const std::string& x) { return x; };
    /// The last statement: the function returns `value`, or the array `result` when
    /// `value` is empty ("return float(x)", "T = x;", "" ...).
    std::function<std::string(const std::string& result, const std::string& value)> finish;
};

class StraightLineCode {
public:
    /// `fields`: parameter_fields for the target (the parameters' own names when empty).
    StraightLineCode(const Model& model, CodeStyle style, std::vector<std::string> fields = {});

    const CodeStyle& style() const { return style_; }
    /// The names of the coordinates and parameters; callers may add their own symbols.
    SymbolNames& names() { return names_; }
    const std::vector<std::string>& fields() const { return fields_; }

    struct Statements {
        std::string locals;       // local copies of the coordinates read
        std::string temporaries;  // the temporaries, under comments of their stages
        int reads = 0;            // ReadsArgument bits: what the program reads (or `passed`)
        SymbolNames names;        // names() and the temporaries' names
    };
    /// How a target writes temporaries that are not one definition each (C++: a sine
    /// and a cosine computed together, two directions of a derivative in one value):
    /// `skip(i)` for a temporary written with an earlier one, `write(i, names)` the
    /// indented lines of temporary i, with every temporary's name in `names`.
    struct TemporaryWriter {
        std::function<bool(size_t i)> skip;
        std::function<std::string(size_t i, const SymbolNames& names)> write;
    };
    /// The statements of `p`; `passed`: arguments the caller reads besides
    /// (ReadsArgument). Each temporary is a CodeStyle::define, or what `writer` writes.
    Statements statements(const Program& p, int passed = 0, const TemporaryWriter* writer = nullptr) const;

    /// Comment lines (indented) on the derivation `f` uses and what the others would
    /// cost; `inlined`: where the shared M is inlined (complete_program).
    std::string derivation_comment(const FunctionPlan& f, bool inlined = false) const;
    /// The assignments of `entries` of a result, `at(row, column)` naming an entry;
    /// zero entries only with `zeros` (else the result starts as zeros).
    std::string assignments(const std::vector<Entry>& entries, const std::function<std::string(int, int)>& at,
                            const SymbolNames& names, bool zeros) const;
    /// The statements (st, of `program`, f's complete program) that compute f's
    /// result in a language with array values.
    std::string array_result(const FunctionSpec& f, const Program& program, const Statements& st,
                             const ArrayForms& forms) const;
    /// One comment line (indented).
    std::string comment(const std::string& text) const;
    std::string expression(const GiNaC::ex& e, const SymbolNames& names) const {
        return print_expression(e, names, style_.expression);
    }

private:
    const Model& model_;
    CodeStyle style_;
    std::vector<std::string> fields_;
    // Per coordinate: the names of q, qd, qdd, and whether they are locals.
    struct Coordinate {
        std::string q, qd, qdd;
        bool local = false;
    };
    std::vector<Coordinate> coordinates_;
    SymbolNames names_;
};

}  // namespace eomgen
