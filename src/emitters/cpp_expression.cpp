#include "emitters/cpp_expression.hpp"

namespace eomgen {

const ExpressionSyntax& cpp_syntax() {
    static const ExpressionSyntax syntax{
        "C++",
        [](const std::string& name, const std::string& args) {
            return "std::" + std::string(name == "abs" ? "fabs" : name) + "(" + args + ")";
        },
        // Without a branch.
        [](const std::string& x) { return "(double((" + x + ") > 0) - double((" + x + ") < 0))"; }};
    return syntax;
}

std::string cpp_double(double x) { return double_literal(x, "C++"); }

std::string cpp_expression(const GiNaC::ex& e, const SymbolNames& names) { return print_expression(e, names, cpp_syntax()); }

}  // namespace eomgen
