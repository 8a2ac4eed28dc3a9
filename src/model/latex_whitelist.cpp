#include "model/latex_whitelist.hpp"

#include <cctype>

namespace eomgen {

const std::set<std::string>& latex_safe_macros() {
    static const std::set<std::string> macros{
        // Greek letters.
        "alpha", "beta", "gamma", "delta", "epsilon", "varepsilon", "zeta", "eta", "theta", "vartheta", "iota",
        "kappa", "lambda", "mu", "nu", "xi", "pi", "varpi", "rho", "varrho", "sigma", "varsigma", "tau", "upsilon",
        "phi", "varphi", "chi", "psi", "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Upsilon",
        "Phi", "Psi", "Omega",
        // Accents and fonts.
        "dot", "ddot", "hat", "widehat", "bar", "overline", "underline", "tilde", "widetilde", "vec", "breve",
        "check", "acute", "grave", "mathrm", "mathit", "mathbf", "mathsf", "mathtt", "mathcal", "mathbb",
        "boldsymbol",
        // Symbols.
        "prime", "ell", "hbar", "partial", "nabla", "infty", "cdot", "times", "circ", "ast", "star", "dagger"};
    return macros;
}

std::string latex_name_problem(const std::string& tex) {
    int depth = 0;
    for (size_t i = 0; i < tex.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(tex[i]);
        if (c == '{') ++depth;
        if (c == '}' && --depth < 0) return "has a '}' without its '{'";
        if (c == '\\') {
            size_t j = i + 1;
            while (j < tex.size() && std::isalpha(static_cast<unsigned char>(tex[j]))) ++j;
            if (j == i + 1) {  // a control symbol
                if (j < tex.size() && std::string(",;! ").find(tex[j]) != std::string::npos) {
                    i = j;
                    continue;
                }
                return "has a backslash not followed by an allowed macro name";
            }
            const std::string name = tex.substr(i + 1, j - i - 1);
            if (!latex_safe_macros().count(name))
                return "uses \\" + name +
                       ", which is not allowed (allowed: Greek letters, accents such as \\dot, \\hat, \\bar, \\tilde, "
                       "fonts such as \\mathrm, \\mathbf, and \\prime, \\ell, \\partial and a few other symbols)";
            i = j - 1;
            continue;
        }
        if (std::isalnum(c) || std::string(" _^{}',.()[]+-*/|=").find(static_cast<char>(c)) != std::string::npos)
            continue;
        if (c >= 0x80) return "has a character outside ASCII (write Greek letters as \\alpha, ...)";
        return std::string("has the character '") + static_cast<char>(c) + "', which is not allowed";
    }
    if (depth != 0) return "has a '{' without its '}'";
    return "";
}

}  // namespace eomgen
