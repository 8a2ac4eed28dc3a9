#include "emitters/notation.hpp"

#include "simplification/ginac_syntax.hpp"

#include <algorithm>
#include <sstream>

#include "kinematics/parallel_axes.hpp"
#include "simplification/inexact_numbers.hpp"
#include "simplification/trig_canonical.hpp"
#include "simplification/trig_products.hpp"
#include "simplification/expansion_budget.hpp"

namespace eomgen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// GiNaC syntax, operands in structural order (ginac_syntax.hpp).
std::string str(const ex& e) { return ginac_syntax(e); }

// Trailing digits of a coordinate name ("theta12" -> "12"), or "".
std::string index_of(const std::string& name) {
    size_t i = name.size();
    while (i > 0 && std::isdigit(static_cast<unsigned char>(name[i - 1]))) --i;
    return i < name.size() && i > 0 ? name.substr(i) : "";
}

void collect_symbols(const ex& e, std::vector<ex>& out) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
        for (const auto& s : out)
            if (s.is_equal(e)) return;
        out.push_back(e);
        return;
    }
    for (size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out);
}

}  // namespace

std::string rational_text(const numeric& n) {
    if (written_as_decimal(n)) return shortest_double_text(n.to_double());
    std::ostringstream s;
    s << n;
    return s.str();
}

Notation::Notation(const Model& model) : model_(model) {
    int r = 0;
    for (const auto& p : model.parameters) rank_[p.name] = r++;
    for (int i = 0; i < model.dof(); ++i) rank_[model.coordinate(i).name] = r++;
    for (int i = 0; i < model.dof(); ++i) rank_[model.coordinate(i).name + "_dot"] = r++;
    for (int i = 0; i < model.dof(); ++i) rank_[model.coordinate(i).name + "_ddot"] = r++;
    for (const auto& link : model.links) collect_symbols(link.mass, mass_symbols_);
    for (const auto& s : model.qd()) split_symbols_.push_back(s);
    for (const auto& s : model.qdd()) split_symbols_.push_back(s);
    const ParallelAxes axes = parallel_axes(model);
    for (int i = 0; i < model.dof(); ++i) angles_.coordinates.push_back(model.coordinate(i).q);
    angles_.parallel_parent = axes.parallel_parent;
    angles_.angle = axes.revolute;
    spatial_ = axes.groups() >= 2;
}

int Notation::rank(const ex& symbol) const {
    auto it = rank_.find(str(symbol));
    return it == rank_.end() ? 1 << 20 : it->second;
}

bool Notation::is_mass_symbol(const ex& symbol) const {
    for (const auto& s : mass_symbols_)
        if (s.is_equal(symbol)) return true;
    return false;
}

std::string Notation::abbreviation(const ex& trig) const {
    const bool is_sin = GiNaC::is_the_function<GiNaC::sin_SERIAL>(trig);
    const bool is_cos = GiNaC::is_the_function<GiNaC::cos_SERIAL>(trig);
    if (!is_sin && !is_cos) return "";
    const ex arg = bounded_expand(trig.op(0), "the notation of the documents");
    std::vector<std::pair<int, std::string>> parts;  // coordinate rank, index digits
    auto take = [&](const ex& t) {
        for (int i = 0; i < model_.dof(); ++i)
            if (t.is_equal(model_.coordinate(i).q)) {
                const std::string d = index_of(model_.coordinate(i).name);
                if (d.empty()) return false;
                parts.emplace_back(i, d);
                return true;
            }
        return false;
    };
    bool ok = true;
    if (GiNaC::is_a<GiNaC::add>(arg)) {
        for (size_t i = 0; i < arg.nops() && ok; ++i) ok = take(arg.op(i));
    } else {
        ok = take(arg);
    }
    if (!ok || parts.empty()) return "";
    std::sort(parts.begin(), parts.end());
    // Multi-digit indices would be ambiguous when concatenated.
    std::string digits;
    for (const auto& p : parts) {
        if (parts.size() > 1 && p.second.size() > 1) return "";
        digits += p.second;
    }
    const std::string name = std::string(is_sin ? "S" : "C") + digits;
    std::string meaning = std::string(is_sin ? "sin(" : "cos(");
    for (size_t i = 0; i < parts.size(); ++i)
        meaning += (i ? " + " : "") + model_.coordinate(parts[i].first).name;
    legend_[name] = meaning + ")";
    return name;
}

AbbreviationMeaning abbreviation_meaning(const std::string& meaning) {
    AbbreviationMeaning m;
    m.is_sin = meaning.rfind("sin(", 0) == 0;
    const std::string args = meaning.substr(4, meaning.size() - 5);
    for (size_t at = 0;;) {
        const size_t plus = args.find(" + ", at);
        m.coordinates.push_back(args.substr(at, plus == std::string::npos ? std::string::npos : plus - at));
        if (plus == std::string::npos) return m;
        at = plus + 3;
    }
}

bool Notation::factor_less(const Factor& a, const Factor& b) const {
    // mass parameters, other parameters, trig abbreviations, velocities.
    auto key = [&](const Factor& f) {
        if (f.is_trig) return std::make_pair(2, 0);
        const int r = rank(f.base);
        const bool vel = r >= static_cast<int>(model_.parameters.size()) + model_.dof();
        if (vel) return std::make_pair(3, r);
        return std::make_pair(is_mass_symbol(f.base) ? 0 : 1, r);
    };
    return key(a) < key(b);
}

std::vector<Factor> Notation::monomial_factors(const ex& m) const {
    std::vector<Factor> factors;
    const ex mf = GiNaC::is_a<GiNaC::mul>(m) ? m : ex(GiNaC::lst{m});
    for (size_t i = 0; i < mf.nops(); ++i) {
        const ex f = mf.op(i);
        if (f.is_equal(1)) continue;
        Factor x;
        if (GiNaC::is_a<GiNaC::power>(f)) {
            x.base = f.op(0);
            x.power = GiNaC::ex_to<numeric>(f.op(1)).to_long();
        } else {
            x.base = f;
        }
        x.name = str(x.base);
        factors.push_back(x);
    }
    std::sort(factors.begin(), factors.end(), [&](const Factor& a, const Factor& b) { return factor_less(a, b); });
    return factors;
}

std::vector<Factor> Notation::trig_factors(const ProductTerm& t) const {
    std::vector<Factor> factors;
    for (const auto& [basis, power] : t.factors) {
        Factor trig;
        trig.is_trig = true;
        trig.base = basis;
        trig.power = power;
        trig.name = abbreviation(basis);
        if (trig.name.empty()) trig.name = str(basis);
        factors.push_back(trig);
    }
    return factors;
}

namespace {

// A coefficient's monomials with the same non-mass factors: c1 m1 L1^2 + c2 m2 L1^2
// is one group, printed (c1 m1 + c2 m2) L1^2.
struct CoefficientGroup {
    std::vector<Factor> other;
    std::vector<std::pair<numeric, std::vector<Factor>>> mass_terms;
};

bool same_factors(const std::vector<Factor>& a, const std::vector<Factor>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (!a[i].base.is_equal(b[i].base) || a[i].power != b[i].power) return false;
    return true;
}

}  // namespace

void Notation::add_coefficient_terms(const ProductTerm& t, const std::vector<Factor>& trig,
                                     const std::vector<Factor>& monomial, std::vector<NotationTerm>& out) const {
    auto less = [&](const Factor& a, const Factor& b) { return factor_less(a, b); };
    // Split the coefficient into monomials; group by the non-mass part.
    const ex nd = GiNaC::numer_denom(t.coefficient);
    const ex num = bounded_expand(nd.op(0), "the notation of the documents");
    const ex den = nd.op(1);
    if (!GiNaC::is_a<numeric>(den)) {
        // A rational function of the parameters: print it whole.
        NotationTerm nt;
        Factor raw;
        raw.base = t.coefficient;
        raw.name = "(" + str(t.coefficient) + ")";
        nt.factors.push_back(raw);
        nt.factors.insert(nt.factors.end(), trig.begin(), trig.end());
        for (const auto& f : monomial) nt.factors.push_back(f);
        out.push_back(nt);
        return;
    }
    std::vector<CoefficientGroup> groups;
    auto add_monomial = [&](const ex& term) {
        numeric c = 1;
        std::vector<Factor> mass, other;
        const ex tf = GiNaC::is_a<GiNaC::mul>(term) ? term : ex(GiNaC::lst{term});
        for (size_t i = 0; i < tf.nops(); ++i) {
            const ex f = tf.op(i);
            if (GiNaC::is_a<numeric>(f)) {
                c *= GiNaC::ex_to<numeric>(f);
                continue;
            }
            Factor x;
            if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::symbol>(f.op(0)) && GiNaC::is_a<numeric>(f.op(1)) &&
                GiNaC::ex_to<numeric>(f.op(1)).is_integer()) {
                x.base = f.op(0);
                x.power = GiNaC::ex_to<numeric>(f.op(1)).to_long();
                x.name = str(x.base);
            } else {
                x.base = f;
                x.name = GiNaC::is_a<GiNaC::symbol>(f) ? str(f) : "(" + str(f) + ")";
            }
            (GiNaC::is_a<GiNaC::symbol>(x.base) && is_mass_symbol(x.base) ? mass : other).push_back(x);
        }
        c /= GiNaC::ex_to<numeric>(den);
        std::sort(mass.begin(), mass.end(), less);
        std::sort(other.begin(), other.end(), less);
        for (auto& g : groups)
            if (same_factors(g.other, other)) {
                g.mass_terms.emplace_back(c, mass);
                return;
            }
        groups.push_back(CoefficientGroup{other, {{c, mass}}});
    };
    if (GiNaC::is_a<GiNaC::add>(num))
        for (size_t i = 0; i < num.nops(); ++i) add_monomial(num.op(i));
    else
        add_monomial(num);
    // Groups in parameter order: L1^2 before L1*L2 before L2^2.
    auto key_of = [&](const std::vector<Factor>& fs) {
        std::vector<std::pair<int, long>> k;
        for (const auto& f : fs) k.emplace_back(rank(f.base), -f.power);
        return k;
    };
    std::stable_sort(groups.begin(), groups.end(),
                     [&](const CoefficientGroup& a, const CoefficientGroup& b) { return key_of(a.other) < key_of(b.other); });
    for (auto& g : groups) {
        std::stable_sort(g.mass_terms.begin(), g.mass_terms.end(),
                         [&](const auto& a, const auto& b) { return key_of(a.second) < key_of(b.second); });
        NotationTerm nt;
        if (g.mass_terms.size() == 1) {
            nt.number = g.mass_terms[0].first;
            nt.factors = g.mass_terms[0].second;
        } else {
            // Pull out a common sign so that the bracket starts positive, and a
            // common integer factor: 2*(m3 + m4), not (2*m3 + 2*m4).
            nt.number = g.mass_terms[0].first.is_negative() ? -1 : 1;
            bool integers = true;
            numeric common = 0;
            for (const auto& mt : g.mass_terms) {
                integers = integers && mt.first.is_integer();
                if (integers) common = GiNaC::gcd(common, mt.first);
            }
            if (integers && common > 1) nt.number *= common;
            for (auto& mt : g.mass_terms) nt.grouped.emplace_back(mt.first / nt.number, mt.second);
        }
        for (const auto& f : g.other) nt.factors.push_back(f);
        nt.factors.insert(nt.factors.end(), trig.begin(), trig.end());
        for (const auto& f : monomial) nt.factors.push_back(f);
        out.push_back(nt);
    }
}

std::vector<NotationTerm> Notation::terms(const ex& e) const {
    // The monomials in the velocities and accelerations, in printing order.
    auto monomials = split_by_monomials(e, split_symbols_);
    auto mono_key = [&](const MonomialTerms& m) {
        std::vector<std::pair<int, long>> k;
        const ex mf = GiNaC::is_a<GiNaC::mul>(m.monomial) ? m.monomial : ex(GiNaC::lst{m.monomial});
        for (size_t i = 0; i < mf.nops(); ++i) {
            const ex f = mf.op(i);
            if (f.is_equal(1)) continue;
            if (GiNaC::is_a<GiNaC::power>(f))
                k.emplace_back(rank(f.op(0)), -GiNaC::ex_to<numeric>(f.op(1)).to_long());
            else
                k.emplace_back(rank(f), -1);
        }
        std::sort(k.begin(), k.end());
        return k;
    };
    std::stable_sort(monomials.begin(), monomials.end(),
                     [&](const MonomialTerms& a, const MonomialTerms& b) { return mono_key(a) < mono_key(b); });
    // Each monomial's coefficient as products of sines and cosines where that is the
    // textbook's form (trig_products.hpp), else the canonical Fourier terms.
    std::vector<std::vector<ProductTerm>> presented;
    for (const auto& mono : monomials) {
        if (auto products = trig_products(mono.terms, angles_, spatial_)) {
            presented.push_back(std::move(*products));
            continue;
        }
        presented.emplace_back();
        for (const auto& t : mono.terms)
            presented.back().push_back(ProductTerm{t.coefficient, t.basis.is_equal(1)
                                                                      ? std::vector<std::pair<ex, int>>{}
                                                                      : std::vector<std::pair<ex, int>>{{t.basis, 1}}});
    }
    std::vector<NotationTerm> out;
    for (size_t mi = 0; mi < monomials.size(); ++mi) {
        const std::vector<Factor> monomial = monomial_factors(monomials[mi].monomial);
        for (const auto& t : presented[mi]) add_coefficient_terms(t, trig_factors(t), monomial, out);
    }
    return out;
}

namespace {

std::string factors_text(const std::vector<Factor>& fs) {
    std::string s;
    for (const auto& f : fs) {
        if (!s.empty()) s += "*";
        s += f.name;
        if (f.power != 1) s += "^" + std::to_string(f.power);
    }
    return s;
}

// "c*f1*f2" with the rational written the lecture's way: m2*L2^2/3, -m2*L1*L2/2.
std::string product_text(const numeric& c, const std::string& body) {
    const numeric a = abs(c);
    const numeric num = a.numer(), den = a.denom();
    std::string s;
    if (body.empty() || written_as_decimal(a)) {
        s = rational_text(a);
        if (!body.empty()) s += "*" + body;
    } else {
        s = (num.is_equal(1) ? "" : rational_text(num) + "*") + body;
        if (!den.is_equal(1)) s += "/" + rational_text(den);
    }
    return s;
}

}  // namespace

std::string Notation::text(const ex& e) const {
    const auto ts = terms(e);
    if (ts.empty()) return "0";
    std::string out;
    for (const auto& t : ts) {
        std::string body;
        if (!t.grouped.empty()) {
            std::string bracket;
            for (const auto& [c, fs] : t.grouped) {
                const std::string p = product_text(c, factors_text(fs));
                if (bracket.empty())
                    bracket = (c.is_negative() ? "-" : "") + p;
                else
                    bracket += (c.is_negative() ? " - " : " + ") + p;
            }
            const std::string rest = factors_text(t.factors);
            const bool alone = rest.empty() && t.number.is_equal(1) && out.empty() && ts.size() == 1;
            body = alone ? bracket : "(" + bracket + ")";
            if (!rest.empty()) body += "*" + rest;
        } else {
            body = factors_text(t.factors);
        }
        const std::string p = t.grouped.empty() ? product_text(t.number, body)
                                                : (t.number.is_equal(1) || t.number.is_equal(-1)
                                                       ? body
                                                       : product_text(t.number, body));
        if (out.empty())
            out = (t.number.is_negative() ? "-" : "") + p;
        else
            out += (t.number.is_negative() ? " - " : " + ") + p;
    }
    return out;
}

}  // namespace eomgen
