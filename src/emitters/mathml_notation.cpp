#include "emitters/mathml_notation.hpp"

#include <sstream>

#include "emitters/mathml_syntax.hpp"
#include "simplification/inexact_numbers.hpp"

namespace eomgen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

const char* const kTimes = "<mo>&#x2062;</mo>";

std::string mn(const numeric& n) {
    std::ostringstream s;
    s << n;
    return "<mn>" + s.str() + "</mn>";
}

std::string parentheses(const std::string& content) {
    return "<mrow><mo>(</mo><mrow>" + content + "</mrow><mo>)</mo></mrow>";
}

}  // namespace

std::string MathmlNotation::abbreviation(const std::string& a) {
    return "<msub><mi>" + xml_escape(a.substr(0, 1)) + "</mi><mn>" + xml_escape(a.substr(1)) + "</mn></msub>";
}

std::string MathmlNotation::expression(const ex& e) const {
    return MathmlSyntax(order_, [](const GiNaC::symbol& s) { return mathml_identifier(s.get_name()); })(e);
}

std::string MathmlNotation::factor(const Factor& f) const {
    std::string out;
    if (f.is_trig) {
        const std::string abbr = notation_.abbreviation(f.base);
        if (!abbr.empty()) {
            out = abbreviation(abbr);
        } else {
            const ex arg = f.base.op(0);
            out = std::string("<mrow><mi>") + (GiNaC::is_the_function<GiNaC::sin_SERIAL>(f.base) ? "sin" : "cos") +
                  "</mi><mo>&#x2061;</mo>" +
                  (GiNaC::is_a<GiNaC::symbol>(arg) ? expression(arg) : parentheses(expression(arg))) + "</mrow>";
        }
    } else if (GiNaC::is_a<GiNaC::symbol>(f.base)) {
        out = mathml_identifier(GiNaC::ex_to<GiNaC::symbol>(f.base).get_name());
    } else {
        out = parentheses(expression(f.base));
    }
    return f.power == 1 ? out : "<msup><mrow>" + out + "</mrow><mn>" + std::to_string(f.power) + "</mn></msup>";
}

// |number| · factors, the number left out when it is 1 and other factors follow.
std::string MathmlNotation::product(const numeric& a, const std::vector<std::string>& factors) const {
    std::vector<std::string> items;
    if (written_as_decimal(a))
        items.push_back("<mn>" + shortest_double_text(a.to_double()) + "</mn>");
    else if (a.is_integer() && (!a.is_equal(1) || factors.empty()))
        items.push_back(mn(a));
    else if (!a.is_integer())
        items.push_back("<mfrac>" + mn(a.numer()) + mn(a.denom()) + "</mfrac>");
    items.insert(items.end(), factors.begin(), factors.end());
    std::string out;
    for (size_t i = 0; i < items.size(); ++i) out += (i ? kTimes : "") + items[i];
    return out;
}

std::string MathmlNotation::terms(const ex& e) const {
    const auto ts = notation_.terms(e);
    if (ts.empty()) return "<mn>0</mn>";
    std::string out;
    for (size_t i = 0; i < ts.size(); ++i) {
        const NotationTerm& t = ts[i];
        std::vector<std::string> factors;
        for (const auto& f : t.factors) factors.push_back(factor(f));
        if (!t.grouped.empty()) {
            std::string bracket;
            for (size_t k = 0; k < t.grouped.size(); ++k) {
                const auto& [c, fs] = t.grouped[k];
                std::vector<std::string> body;
                for (const auto& f : fs) body.push_back(factor(f));
                bracket += std::string(c.is_negative() ? "<mo>&#x2212;</mo>" : k ? "<mo>+</mo>" : "") + product(abs(c), body);
            }
            const bool alone = factors.empty() && t.number.is_equal(1) && ts.size() == 1;
            if (alone) {
                out += bracket;
                continue;
            }
            factors.insert(factors.begin(), parentheses(bracket));
        }
        out += std::string(t.number.is_negative() ? "<mo>&#x2212;</mo>" : i ? "<mo>+</mo>" : "") + product(abs(t.number), factors);
    }
    return out;
}

}  // namespace eomgen
