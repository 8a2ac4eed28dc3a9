#include "model/expression.hpp"

#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

namespace eomgen {

namespace {

const std::set<std::string>& allowed_functions() {
    static const std::set<std::string> f{"sin", "cos", "tan", "sqrt", "exp"};
    return f;
}

// Rewrites decimal literals as exact fractions ("0.15" -> "(15/100)",
// "1e-3" -> "(1/1000)") and checks identifiers against the table and the
// allowed functions. Returns the rewritten text.
std::string rewrite_literals(const std::string& text, const GiNaC::symtab& table,
                             const SourceLocation& where) {
    std::string out;
    size_t i = 0;
    const size_t n = text.size();
    while (i < n) {
        const char c = text[i];
        if (std::isdigit(static_cast<unsigned char>(c)) ||
            (c == '.' && i + 1 < n && std::isdigit(static_cast<unsigned char>(text[i + 1])))) {
            std::string mant_int, mant_frac;
            while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) mant_int += text[i++];
            if (i < n && text[i] == '.') {
                ++i;
                while (i < n && std::isdigit(static_cast<unsigned char>(text[i])))
                    mant_frac += text[i++];
            }
            long exponent = 0;
            if (i < n && (text[i] == 'e' || text[i] == 'E')) {
                size_t j = i + 1;
                bool neg = false;
                if (j < n && (text[j] == '+' || text[j] == '-')) neg = text[j++] == '-';
                if (j < n && std::isdigit(static_cast<unsigned char>(text[j]))) {
                    std::string ex;
                    while (j < n && std::isdigit(static_cast<unsigned char>(text[j]))) ex += text[j++];
                    if (ex.size() > 6) throw ModelError(where, "number out of range in '" + text + "'");
                    exponent = std::stol(ex) * (neg ? -1 : 1);
                    i = j;
                }
            }
            std::string digits = mant_int + mant_frac;
            while (digits.size() > 1 && digits[0] == '0') digits.erase(0, 1);
            if (digits.empty()) digits = "0";
            long scale = static_cast<long>(mant_frac.size()) - exponent;
            if (scale > 400 || scale < -400)
                throw ModelError(where, "number out of range in '" + text + "'");
            std::string num = digits, den = "1";
            if (scale > 0)
                den += std::string(static_cast<size_t>(scale), '0');
            else if (scale < 0 && digits != "0")
                num += std::string(static_cast<size_t>(-scale), '0');
            out += "(" + num + "/" + den + ")";
            continue;
        }
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            std::string id;
            while (i < n && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_'))
                id += text[i++];
            size_t j = i;
            while (j < n && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
            const bool is_call = j < n && text[j] == '(';
            if (is_call) {
                if (!allowed_functions().count(id))
                    throw ModelError(where, "unknown function '" + id +
                                                "' (allowed: sin, cos, tan, sqrt, exp)");
            } else if (id != "pi" && !table.count(id)) {
                throw ModelError(where, "unknown name '" + id + "' in '" + text +
                                            "' (declare it under parameters)");
            }
            out += id;
            continue;
        }
        if (std::isspace(static_cast<unsigned char>(c)) || std::string("+-*/^(),").find(c) != std::string::npos) {
            out += c;
            ++i;
            continue;
        }
        throw ModelError(where, std::string("unexpected character '") + c + "' in '" + text + "'");
    }
    return out;
}

}  // namespace

bool is_identifier(const std::string& s) {
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    for (char c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    return true;
}

GiNaC::ex parse_expression(const std::string& text, const GiNaC::symtab& table,
                           const SourceLocation& where) {
    bool blank = true;
    for (char c : text)
        if (!std::isspace(static_cast<unsigned char>(c))) blank = false;
    if (blank) throw ModelError(where, "empty expression");
    const std::string rewritten = rewrite_literals(text, table, where);
    GiNaC::symtab t = table;
    t["pi"] = GiNaC::Pi;
    GiNaC::parser reader(t, true);
    try {
        return reader(rewritten);
    } catch (const std::exception& e) {
        if (std::string(e.what()).find("division by zero") != std::string::npos)
            throw ModelError(where, "division by zero in '" + text + "'");
        throw ModelError(where, "cannot parse expression '" + text + "'");
    }
}

double numeric_value(const GiNaC::ex& e, const SourceLocation& where, const std::string& what) {
    const GiNaC::ex v = GiNaC::evalf(e);
    if (!GiNaC::is_a<GiNaC::numeric>(v))
        throw ModelError(where, what + " must be a number, not '" + [&] {
            std::ostringstream s;
            s << e;
            return s.str();
        }() + "'");
    const GiNaC::numeric& num = GiNaC::ex_to<GiNaC::numeric>(v);
    if (!num.is_real()) throw ModelError(where, what + " is not a real number");
    const double d = num.to_double();
    if (!std::isfinite(d)) throw ModelError(where, what + " is not finite");
    return d;
}

}  // namespace eomgen
