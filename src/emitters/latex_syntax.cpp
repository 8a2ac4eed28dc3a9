#include "emitters/latex_syntax.hpp"

namespace eomgen {

std::string LatexSyntax::apply(const std::string& f, const std::vector<std::string>& arguments) const {
    std::string s = f + "\\left(";
    for (size_t i = 0; i < arguments.size(); ++i) s += (i ? ", " : "") + arguments[i];
    return s + "\\right)";
}

std::string LatexSyntax::function_name(const std::string& f) const {
    if (f == "sin" || f == "cos" || f == "tan" || f == "exp" || f == "log") return "\\" + f;
    if (f == "abs") return "\\operatorname{abs}";
    if (f == "csgn") return "\\operatorname{sgn}";
    return "\\operatorname{" + f + "}";
}

}  // namespace eomgen
