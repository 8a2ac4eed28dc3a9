#include "emitters/latex_notation.hpp"

#include "emitters/code_text.hpp"
#include "emitters/latex_syntax.hpp"
#include "simplification/inexact_numbers.hpp"

#include <cctype>
#include <set>
#include <sstream>

namespace eomgen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

const std::set<std::string>& greek() {
    static const std::set<std::string> g{
        "alpha", "beta",  "gamma", "delta", "epsilon", "zeta",  "eta",     "theta", "iota",  "kappa",
        "lambda", "mu",   "nu",    "xi",    "rho",     "sigma", "tau",     "upsilon", "phi", "chi",
        "psi",   "omega", "Gamma", "Delta", "Theta",   "Lambda", "Xi",     "Pi",    "Sigma", "Upsilon",
        "Phi",   "Psi",   "Omega", "varphi", "vartheta"};
    return g;
}

// A name as kernel and subscript: theta1 -> (\theta, 1), lc1 -> (l, c1).
std::pair<std::string, std::string> kernel_and_subscript(const std::string& name) {
    std::string head = name, tail;
    const size_t us = name.find('_');
    if (us != std::string::npos && us > 0) {
        head = name.substr(0, us);
        tail = name.substr(us + 1);
    }
    size_t i = 0;
    while (i < head.size() && std::isalpha(static_cast<unsigned char>(head[i]))) ++i;
    const std::string letters = head.substr(0, i), rest = head.substr(i);
    std::string kernel, sub;
    if (greek().count(letters)) {
        kernel = "\\" + letters;
        sub = rest;
    } else if (letters.size() == 1) {
        kernel = letters;
        sub = rest;
    } else if (letters.size() <= 3 && !letters.empty()) {
        kernel = letters.substr(0, 1);
        sub = letters.substr(1) + rest;
    } else {
        kernel = "\\mathit{" + letters + "}";
        sub = rest;
    }
    if (!tail.empty()) {
        std::string t;
        for (char c : tail) t += c == '_' ? std::string("\\_") : std::string(1, c);
        sub += (sub.empty() ? "" : ",") + std::string(tail.size() > 1 ? "\\mathrm{" + t + "}" : t);
    }
    return {kernel, sub};
}

// The name without `suffix`, or "" when it does not end so.
std::string strip_suffix(const std::string& s, const std::string& suffix) {
    return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0
               ? s.substr(0, s.size() - suffix.size())
               : "";
}

}  // namespace

double latex_width(const std::string& s) {
    static const std::set<std::string> invisible{"left", "right", "frac", "dot", "ddot", "mathit", "mathrm",
                                                 "tfrac", "dfrac", "cdot"};
    double w = 0;
    int script_depth = 0;
    std::vector<bool> script_group;
    bool pending_script = false;
    for (size_t i = 0; i < s.size(); ++i) {
        const char c = s[i];
        const double scale = script_depth > 0 ? 0.7 : 1.0;
        if (c == '\\') {
            size_t j = i + 1;
            while (j < s.size() && std::isalpha(static_cast<unsigned char>(s[j]))) ++j;
            const std::string cmd = s.substr(i + 1, j - i - 1);
            if (cmd.empty()) {  // \, \; \! etc.
                w += 0.3;
                i = j;
                continue;
            }
            if (!invisible.count(cmd)) w += (cmd == "quad" ? 2.0 : 1.0) * scale;
            i = j - 1;
            pending_script = false;
            continue;
        }
        if (c == '^' || c == '_') {
            pending_script = true;
            continue;
        }
        if (c == '{') {
            script_group.push_back(pending_script);
            if (pending_script) ++script_depth;
            pending_script = false;
            continue;
        }
        if (c == '}') {
            if (!script_group.empty()) {
                if (script_group.back()) --script_depth;
                script_group.pop_back();
            }
            continue;
        }
        if (c == ' ') continue;
        const double glyph = (c == '+' || c == '-' || c == '=') ? 1.6 : 1.0;
        w += glyph * (pending_script ? 0.7 : scale);
        pending_script = false;
    }
    return w;
}

namespace {

std::string coefficient_latex(const numeric& a, bool body_empty) {
    // a > 0
    if (a.is_equal(1)) return body_empty ? "1" : "";
    std::ostringstream s;
    if (written_as_decimal(a)) return shortest_double_text(a.to_double()) + (body_empty ? "" : " ");
    if (a.is_integer()) {
        s << a;
        return s.str() + (body_empty ? "" : " ");
    }
    s << "\\frac{" << a.numer() << "}{" << a.denom() << "}";
    return s.str() + (body_empty ? "" : " ");
}

}  // namespace

std::string latex_name(const Model& model, const std::string& name) {
    std::string base = strip_suffix(name, "_ddot");
    std::string accent = "\\ddot";
    if (base.empty()) {
        base = strip_suffix(name, "_dot");
        accent = "\\dot";
    }
    if (base.empty()) {
        base = name;
        accent.clear();
        if (const Parameter* p = model.find_parameter(name); p && !p->latex.empty()) return p->latex;
    }
    auto [kernel, sub] = kernel_and_subscript(base);
    std::string out = accent.empty() ? kernel : accent + "{" + kernel + "}";
    if (!sub.empty()) out += "_{" + sub + "}";
    return out;
}

std::string latex_escape_text(const std::string& text) {
    std::string out;
    for (char c : escape_unprintable(text, document_escape)) {
        switch (c) {
            case '\\': out += "\\textbackslash{}"; break;
            case '{': out += "\\{"; break;
            case '}': out += "\\}"; break;
            case '$': out += "\\$"; break;
            case '&': out += "\\&"; break;
            case '#': out += "\\#"; break;
            case '%': out += "\\%"; break;
            case '_': out += "\\_"; break;
            case '^': out += "\\^{}"; break;
            case '~': out += "\\~{}"; break;
            default: out += c;
        }
    }
    return out;
}

LatexNotation::LatexNotation(const Notation& notation) : notation_(notation) {}

std::string LatexNotation::abbreviation_latex(const std::string& a) {
    return a.substr(0, 1) + "_{" + a.substr(1) + "}";
}

std::string LatexNotation::expression_latex(const ex& e) const {
    const Model& model = notation_.model();
    return LatexSyntax(order_, [&](const GiNaC::symbol& s) { return latex_name(model, s.get_name()); })(e);
}

std::string LatexNotation::factor_latex(const Factor& f, double& width) const {
    std::string out;
    if (f.is_trig) {
        const std::string abbr = notation_.abbreviation(f.base);
        if (!abbr.empty()) {
            out = abbreviation_latex(abbr);
        } else {
            const bool is_sin = GiNaC::is_the_function<GiNaC::sin_SERIAL>(f.base);
            const ex arg = f.base.op(0);
            out = std::string(is_sin ? "\\sin" : "\\cos") +
                  (GiNaC::is_a<GiNaC::symbol>(arg) ? " " + expression_latex(arg) : "\\left(" + expression_latex(arg) + "\\right)");
        }
    } else if (GiNaC::is_a<GiNaC::symbol>(f.base)) {
        out = latex_name(notation_.model(), GiNaC::ex_to<GiNaC::symbol>(f.base).get_name());
    } else {
        out = "\\left(" + expression_latex(f.base) + "\\right)";
    }
    if (f.power != 1) out += "^{" + std::to_string(f.power) + "}";
    width += latex_width(out) + 0.2;
    return out;
}

std::vector<LatexTerm> LatexNotation::terms(const ex& e) const {
    std::vector<LatexTerm> out;
    const auto ts = notation_.terms(e);
    for (const auto& t : ts) {
        LatexTerm lt;
        lt.negative = t.number.is_negative();
        std::string factors;
        double fw = 0;
        for (const auto& f : t.factors) factors += (factors.empty() ? "" : " ") + factor_latex(f, fw);
        if (!t.grouped.empty()) {
            std::string bracket;
            double bw = 0;
            for (const auto& [c, fs] : t.grouped) {
                std::string body;
                for (const auto& f : fs) body += (body.empty() ? "" : " ") + factor_latex(f, bw);
                const std::string coef = coefficient_latex(abs(c), body.empty());
                bw += latex_width(coef) + 1.6;
                if (bracket.empty())
                    bracket = (c.is_negative() ? "-" : "") + coef + body;
                else
                    bracket += (c.is_negative() ? " - " : " + ") + coef + body;
            }
            const bool alone = factors.empty() && abs(t.number).is_equal(1) && ts.size() == 1;
            const std::string number = coefficient_latex(abs(t.number), false);
            lt.body = number + (alone ? bracket : "\\left(" + bracket + "\\right)") + (factors.empty() ? "" : " " + factors);
            lt.width = latex_width(number) + bw + 1.0 + fw;
        } else {
            const std::string number = coefficient_latex(abs(t.number), factors.empty());
            lt.body = number + factors;
            lt.width = latex_width(number) + fw;
        }
        out.push_back(lt);
    }
    return out;
}

std::string LatexNotation::inline_math(const ex& e) const {
    const auto ts = terms(e);
    if (ts.empty()) return "0";
    std::string s;
    for (size_t i = 0; i < ts.size(); ++i)
        s += (i == 0 ? (ts[i].negative ? "-" : "") : (ts[i].negative ? " - " : " + ")) + ts[i].body;
    return s;
}

double LatexNotation::width(const ex& e) const {
    double w = 0;
    for (const auto& t : terms(e)) w += t.width + 1.6;
    return w;
}

std::vector<std::string> LatexNotation::rows(const ex& e, double row_width) const {
    const auto ts = terms(e);
    if (ts.empty()) return {"0"};
    std::vector<std::string> rows;
    std::string row;
    double w = 0;
    for (size_t i = 0; i < ts.size(); ++i) {
        const double tw = ts[i].width + 1.6;
        if (!row.empty() && w + tw > row_width) {
            rows.push_back(row);
            row.clear();
            w = 0;
        }
        if (i == 0)
            row = ts[i].negative ? "-" + ts[i].body : ts[i].body;
        else if (row.empty())
            row = std::string("{}") + (ts[i].negative ? "- " : "+ ") + ts[i].body;
        else
            row += (ts[i].negative ? " - " : " + ") + ts[i].body;
        w += tw;
    }
    rows.push_back(row);
    return rows;
}

}  // namespace eomgen
