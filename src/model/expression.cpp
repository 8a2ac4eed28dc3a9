#include "model/expression.hpp"

#include "simplification/expansion_budget.hpp"

#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace eomgen {

namespace {

const std::set<std::string>& allowed_functions() {
    static const std::set<std::string> f{"sin", "cos", "tan", "sqrt", "exp"};
    return f;
}

// Limits on an expression, checked before GiNaC's recursive parser sees it (whose
// stack a deep nesting overflows) and before it evaluates a power (10^(10^10)).
constexpr size_t max_length = 10000;   // characters
constexpr int max_nesting = 100;       // parentheses, function calls included
constexpr int max_signs = 8;           // consecutive + and - signs
constexpr long max_exponent = 1000;    // |n| of a numeric exponent
constexpr long max_power_bits = 20000; // bits of an exact number raised to a power

[[noreturn]] void refuse(const SourceLocation& where, const std::string& text, const std::string& why) {
    std::string shown = text.size() > 60 ? text.substr(0, 60) + "..." : text;
    throw ModelError(where, why + " in '" + shown + "'");
}

// Rewrites decimal literals as exact fractions ("0.15" -> "(15/100)",
// "1e-3" -> "(1/1000)"), checks identifiers against the table and the allowed
// functions, and renames every name of the table to a private one bound in
// `renamed` (so that GiNaC's parser cannot read a parameter named Catalan or Euler
// as its own constant). Refuses nesting and runs of signs beyond the limits.
std::string rewrite_literals(const std::string& text, const GiNaC::symtab& table,
                             const SourceLocation& where, GiNaC::symtab& renamed) {
    std::string out;
    size_t i = 0;
    const size_t n = text.size();
    int depth = 0, signs = 0;
    std::map<std::string, std::string> private_name;
    while (i < n) {
        const char c = text[i];
        if (c == '(' && ++depth > max_nesting)
            refuse(where, text, "parentheses nested more than " + std::to_string(max_nesting) + " deep");
        if (c == ')') --depth;
        if (c == '+' || c == '-') {
            if (++signs > max_signs) refuse(where, text, "more than " + std::to_string(max_signs) + " signs in a row");
        } else if (!std::isspace(static_cast<unsigned char>(c))) {
            signs = 0;
        }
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
                // GiNaC's parser calls a function given no argument with none, and
                // its evaluation then reads past the empty list (a crash: "sin()").
                size_t k = j + 1;
                while (k < n && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
                if (k < n && text[k] == ')')
                    throw ModelError(where, "function '" + id + "' called without an argument in '" + text + "'");
                out += id;
            } else if (id == "pi") {
                out += id;
            } else if (const auto it = table.find(id); it != table.end()) {
                auto [name, fresh] = private_name.emplace(id, "eomgen_name_" + std::to_string(private_name.size()));
                if (fresh) renamed[name->second] = it->second;
                out += name->second;
            } else {
                throw ModelError(where, "unknown name '" + id + "' in '" + text +
                                            "' (declare it under parameters)");
            }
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

// The extent [begin, end) of the operand that starts at or after `i` (signs, then a
// number, a name, a call or a parenthesized group); npos when there is none.
std::pair<size_t, size_t> operand_after(const std::string& s, size_t i) {
    const size_t n = s.size();
    while (i < n && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    const size_t begin = i;
    if (i < n && (s[i] == '+' || s[i] == '-')) {
        // GiNaC reads a sign after an operator as applying to the rest of the group
        // (2^-1+3 is 2^(-1+3)): the operand runs to the group's end.
        for (int depth = 0; i < n; ++i) {
            if (s[i] == '(') ++depth;
            if ((s[i] == ')' || s[i] == ',') && depth-- == 0) break;
        }
        return {begin, i};
    }
    if (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_' || s[i] == '.') {
        while (i < n && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_' || s[i] == '.' ||
                         ((s[i] == '+' || s[i] == '-') && (s[i - 1] == 'e' || s[i - 1] == 'E') &&
                          std::isdigit(static_cast<unsigned char>(s[begin])))))
            ++i;
        size_t j = i;
        while (j < n && std::isspace(static_cast<unsigned char>(s[j]))) ++j;
        if (j == n || s[j] != '(') return {begin, i};
        i = j;
    }
    if (s[i] != '(') return {std::string::npos, std::string::npos};
    for (int depth = 0; i < n; ++i) {
        if (s[i] == '(') ++depth;
        if (s[i] == ')' && --depth == 0) return {begin, i + 1};
    }
    return {std::string::npos, std::string::npos};
}

// The extent [begin, end) of the operand that ends just before `i`; npos when none.
std::pair<size_t, size_t> operand_before(const std::string& s, size_t i) {
    while (i > 0 && std::isspace(static_cast<unsigned char>(s[i - 1]))) --i;
    const size_t end = i;
    if (i > 0 && s[i - 1] == ')') {
        for (int depth = 0; i > 0; --i) {
            if (s[i - 1] == ')') ++depth;
            if (s[i - 1] == '(' && --depth == 0) break;
        }
        if (i == 0) return {std::string::npos, std::string::npos};
        --i;  // at '('; a function name before it belongs to the operand
    }
    while (i > 0 && (std::isalnum(static_cast<unsigned char>(s[i - 1])) || s[i - 1] == '_' || s[i - 1] == '.')) --i;
    if (i == end) return {std::string::npos, std::string::npos};
    return {i, end};
}

// True when `e` has a power whose exponent is not a number (a^b, exp is not one).
bool has_symbolic_power(const GiNaC::ex& e) {
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::power>(*it) && !GiNaC::is_a<GiNaC::numeric>(it->op(1))) return true;
    return false;
}

// Before GiNaC evaluates `BASE ^ EXPONENT` (an exact 10^(10^10) would take hours),
// each operand is parsed on its own: a numeric exponent must be at most
// max_exponent in size, and an exact number raised to a power must stay below
// max_power_bits.
// Operands already parsed in one parse_expression, by their text: nested powers
// ((((a^2)^2)^2)...) would otherwise be parsed again for every enclosing power.
using ParsedOperands = std::map<std::string, GiNaC::ex>;

GiNaC::ex parse_checked(const std::string& text, const GiNaC::symtab& table, const SourceLocation& where,
                        ParsedOperands& parsed);

GiNaC::ex parse_operand(const std::string& text, const GiNaC::symtab& table, const SourceLocation& where,
                        ParsedOperands& parsed) {
    if (const auto it = parsed.find(text); it != parsed.end()) return it->second;
    const GiNaC::ex e = parse_checked(text, table, where, parsed);
    parsed.emplace(text, e);
    return e;
}

void check_power_operands(const std::string& text, const GiNaC::symtab& table, const SourceLocation& where,
                          ParsedOperands& parsed) {
    for (size_t i = text.find('^'); i != std::string::npos; i = text.find('^', i + 1)) {
        const auto [eb, ee] = operand_after(text, i + 1);
        const auto [bb, be] = operand_before(text, i);
        // A syntax error: refused here, since GiNaC's parser evaluates what comes
        // before the error (7^7777777777(^1 computed 7^7777777777 exactly).
        if (eb == std::string::npos || bb == std::string::npos)
            throw ModelError(where, "cannot parse expression '" + text + "'");
        const GiNaC::ex exponent = parse_operand(text.substr(eb, ee - eb), table, where, parsed);
        if (!GiNaC::is_a<GiNaC::numeric>(exponent)) continue;  // not evaluated by GiNaC; see check_powers
        const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(exponent);
        if (!n.is_real() || GiNaC::abs(n) > max_exponent)
            refuse(where, text, "an exponent beyond " + std::to_string(max_exponent) + " in size");
        const GiNaC::ex base = parse_operand(text.substr(bb, be - bb), table, where, parsed);
        if (!GiNaC::is_a<GiNaC::numeric>(base) || !GiNaC::ex_to<GiNaC::numeric>(base).is_rational()) continue;
        const GiNaC::numeric& b = GiNaC::ex_to<GiNaC::numeric>(base);
        const long bits = GiNaC::numer(b).int_length() + GiNaC::denom(b).int_length();
        if (static_cast<double>(bits) * GiNaC::abs(n).to_double() > max_power_bits)
            refuse(where, text, "an exact number raised to a power too large to compute");
    }
}

// After parsing: GiNaC combines powers ((x^1000)^1000 is x^1000000), so the result's
// exponents are checked too, and a symbolic exponent may not have a symbolic power
// of its own (a tower such as a^(b^c)).
void check_powers(const GiNaC::ex& e, const std::string& text, const SourceLocation& where) {
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::power>(*it)) continue;
        const GiNaC::ex exponent = it->op(1);
        if (GiNaC::is_a<GiNaC::numeric>(exponent)) {
            const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(exponent);
            if (!n.is_real() || GiNaC::abs(n) > max_exponent)
                refuse(where, text, "an exponent beyond " + std::to_string(max_exponent) + " in size");
        } else if (has_symbolic_power(exponent)) {
            refuse(where, text, "a power in an exponent (a tower of powers)");
        }
    }
}

}  // namespace

bool is_identifier(const std::string& s) {
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    for (char c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    return true;
}

namespace {

GiNaC::ex parse_checked(const std::string& text, const GiNaC::symtab& table, const SourceLocation& where,
                        ParsedOperands& parsed) {
    bool blank = true;
    for (char c : text)
        if (!std::isspace(static_cast<unsigned char>(c))) blank = false;
    if (blank) throw ModelError(where, "empty expression");
    if (text.size() > max_length)
        refuse(where, text, "an expression longer than " + std::to_string(max_length) + " characters");
    GiNaC::symtab t;
    const std::string rewritten = rewrite_literals(text, table, where, t);
    check_power_operands(text, table, where, parsed);
    t["pi"] = GiNaC::Pi;
    GiNaC::parser reader(t, true);
    GiNaC::ex e;
    try {
        e = reader(rewritten);
    } catch (const std::exception& e) {
        if (std::string(e.what()).find("division by zero") != std::string::npos)
            throw ModelError(where, "division by zero in '" + text + "'");
        throw ModelError(where, "cannot parse expression '" + text + "'");
    }
    check_powers(e, text, where);
    // The derivation multiplies and expands what the model gives (simplification/
    // expansion_budget.hpp); a formula that alone would expand to more terms than
    // any physical quantity has is refused here, where it can be pointed at.
    const double terms = expanded_terms_bound(e);
    if (terms > max_input_terms)
        refuse(where, text,
               "a formula that multiplies out to up to " + terms_text(terms) + " terms (at most " +
                   terms_text(max_input_terms) + " are allowed; a number or a parameter is one)");
    return e;
}

// Refuses a power whose exponent, or whose exact base raised to its exponent, is
// beyond the limits of check_power_operands once `values` are put in.
void check_power_at(const GiNaC::ex& p, const GiNaC::exmap& values, const SourceLocation& where,
                    const std::string& text) {
    GiNaC::ex exponent, base;
    try {
        exponent = GiNaC::evalf(p.op(1).subs(values));
        base = p.op(0).subs(values);
    } catch (const std::exception&) {
        return;  // division by zero and the like: reported by the whole expression's evaluation
    }
    if (!GiNaC::is_a<GiNaC::numeric>(exponent)) return;  // depends on the coordinates
    const GiNaC::numeric n = GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(exponent));
    if (n > max_exponent)
        refuse(where, text, "an exponent beyond " + std::to_string(max_exponent) + " in size at the parameters' values");
    if (!GiNaC::is_a<GiNaC::numeric>(base) || !GiNaC::ex_to<GiNaC::numeric>(base).is_rational()) return;
    const GiNaC::numeric& b = GiNaC::ex_to<GiNaC::numeric>(base);
    const long bits = GiNaC::numer(b).int_length() + GiNaC::denom(b).int_length();
    if (static_cast<double>(bits) * n.to_double() > max_power_bits)
        refuse(where, text, "an exact number raised to a power too large to compute at the parameters' values");
}

}  // namespace

void check_powers_at(const GiNaC::ex& e, const GiNaC::exmap& values, const SourceLocation& where,
                     const std::string& text) {
    // Inner powers first: an outer one's base and exponent are then cheap to evaluate.
    for (GiNaC::const_postorder_iterator it = e.postorder_begin(); it != e.postorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::power>(*it)) check_power_at(*it, values, where, text);
}

GiNaC::ex parse_expression(const std::string& text, const GiNaC::symtab& table,
                           const SourceLocation& where) {
    ParsedOperands parsed;
    return parse_checked(text, table, where, parsed);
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
    double d = num.to_double();
    // CLN flushes a value below the smallest normal double (2.2e-308) to 0; scaled up
    // first and back down with ldexp, it keeps the subnormal double nearest to it.
    if (d == 0 && !num.is_zero()) d = std::ldexp((num * GiNaC::numeric(2).power(600)).to_double(), -600);
    if (!std::isfinite(d)) throw ModelError(where, what + " is not finite");
    return d;
}

}  // namespace eomgen
