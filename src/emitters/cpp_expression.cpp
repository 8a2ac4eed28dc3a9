#include "emitters/cpp_expression.hpp"

namespace eomgen {

ExpressionSyntax cpp_syntax(std::set<std::string>* functions) {
    return ExpressionSyntax{
        "C++",
        // "name(": unqualified, so that argument-dependent lookup finds a scalar type's
        // own overload; the caller declares `using std::name;`.
        [functions](const std::string& name, const std::string& args) {
            if (functions) functions->insert(name);
            return name + "(" + args + ")";
        },
        // Without a branch.
        [](const std::string& x) { return "(double((" + x + ") > 0.0) - double((" + x + ") < 0.0))"; }};
}

std::string cpp_double(double x) { return double_literal(x, "C++"); }

std::string cpp_expression(const GiNaC::ex& e, const SymbolNames& names, std::set<std::string>* functions) {
    return print_expression(e, names, cpp_syntax(functions));
}

}  // namespace eomgen
