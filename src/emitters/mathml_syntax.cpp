#include "emitters/mathml_syntax.hpp"

#include "emitters/code_text.hpp"

#include <cctype>
#include <map>
#include <vector>

namespace eomgen {

namespace {

const char* const kApply = "<mo>&#x2061;</mo>";  // function application

std::string mn(const std::string& digits) { return "<mn>" + xml_escape(digits) + "</mn>"; }
std::string mrow(const std::string& content) { return "<mrow>" + content + "</mrow>"; }
std::string parentheses(const std::string& content) {
    return "<mrow><mo>(</mo>" + mrow(content) + "<mo>)</mo></mrow>";
}

const std::map<std::string, std::string>& greek() {
    static const std::map<std::string, std::string> letters = {
        {"alpha", "&#x3B1;"}, {"beta", "&#x3B2;"},   {"gamma", "&#x3B3;"},  {"delta", "&#x3B4;"},
        {"epsilon", "&#x3B5;"}, {"zeta", "&#x3B6;"}, {"eta", "&#x3B7;"},    {"theta", "&#x3B8;"},
        {"iota", "&#x3B9;"},  {"kappa", "&#x3BA;"},  {"lambda", "&#x3BB;"}, {"mu", "&#x3BC;"},
        {"nu", "&#x3BD;"},    {"xi", "&#x3BE;"},     {"pi", "&#x3C0;"},     {"rho", "&#x3C1;"},
        {"sigma", "&#x3C3;"}, {"tau", "&#x3C4;"},    {"upsilon", "&#x3C5;"}, {"phi", "&#x3C6;"},
        {"chi", "&#x3C7;"},   {"psi", "&#x3C8;"},    {"omega", "&#x3C9;"},  {"Gamma", "&#x393;"},
        {"Delta", "&#x394;"}, {"Theta", "&#x398;"},  {"Lambda", "&#x39B;"}, {"Xi", "&#x39E;"},
        {"Pi", "&#x3A0;"},    {"Sigma", "&#x3A3;"},  {"Phi", "&#x3A6;"},    {"Psi", "&#x3A8;"},
        {"Omega", "&#x3A9;"}};
    return letters;
}

}  // namespace

std::string xml_escape(const std::string& s) {
    std::string out;
    for (char c : escape_unprintable(s, document_escape)) {
        if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

std::string mathml_identifier(const std::string& full) {
    std::string name = full;
    int dots = 0;
    auto ends_with = [&](const std::string& tail) {
        return name.size() > tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
    };
    if (ends_with("_ddot")) {
        dots = 2;
        name.erase(name.size() - 5);
    } else if (ends_with("_dot")) {
        dots = 1;
        name.erase(name.size() - 4);
    }
    std::string base = name, sub;
    const size_t underscore = name.find('_');
    if (underscore != std::string::npos && underscore > 0 && underscore + 1 < name.size()) {
        base = name.substr(0, underscore);
        sub = name.substr(underscore + 1);
    } else {
        size_t k = name.size();
        while (k > 1 && std::isdigit(static_cast<unsigned char>(name[k - 1]))) --k;
        if (k < name.size()) {
            base = name.substr(0, k);
            sub = name.substr(k);
        }
    }
    const auto g = greek().find(base);
    std::string mi = g != greek().end() ? "<mi>" + g->second + "</mi>"
                                        : base.size() == 1 ? "<mi>" + xml_escape(base) + "</mi>"
                                                           : "<mi mathvariant=\"normal\">" + xml_escape(base) + "</mi>";
    if (dots > 0)
        mi = "<mover accent=\"true\">" + mi + "<mo>" + (dots == 1 ? "&#x2D9;" : "&#xA8;") + "</mo></mover>";
    if (sub.empty()) return mi;
    const bool digits = sub.find_first_not_of("0123456789") == std::string::npos;
    const auto gs = greek().find(sub);
    const std::string s = digits ? mn(sub) : gs != greek().end() ? "<mi>" + gs->second + "</mi>" : "<mi>" + xml_escape(sub) + "</mi>";
    return "<msub>" + mi + s + "</msub>";
}

std::string MathmlSyntax::digits(const std::string& text) const { return mn(text); }
std::string MathmlSyntax::other_constant(const std::string& text) const { return "<mi>" + xml_escape(text) + "</mi>"; }
std::string MathmlSyntax::other(const std::string& text) const { return "<mtext>" + xml_escape(text) + "</mtext>"; }
std::string MathmlSyntax::fraction(const std::string& top, const std::string& bottom) const {
    return "<mfrac>" + mrow(top) + mrow(bottom) + "</mfrac>";
}
std::string MathmlSyntax::root(const std::string& x) const { return "<msqrt>" + mrow(x) + "</msqrt>"; }
std::string MathmlSyntax::power(const std::string& base, const std::string& exponent) const {
    return "<msup>" + mrow(base) + mrow(exponent) + "</msup>";
}
std::string MathmlSyntax::parenthesized(const std::string& x) const { return parentheses(x); }
std::string MathmlSyntax::apply_to_symbol(const std::string& f, const std::string& argument) const {
    return mrow(f + kApply + argument);
}
std::string MathmlSyntax::apply(const std::string& f, const std::vector<std::string>& arguments) const {
    std::string args;
    for (size_t i = 0; i < arguments.size(); ++i) args += (i ? "<mo>,</mo>" : "") + arguments[i];
    return mrow(f + kApply + parentheses(args));
}
std::string MathmlSyntax::function_name(const std::string& f) const {
    return f == "csgn" ? "<mi>sgn</mi>" : "<mi>" + xml_escape(f) + "</mi>";
}

}  // namespace eomgen
