#include "simplification/trig_canonical.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <unordered_map>

#include "simplification/canonical_order.hpp"
#include "simplification/expansion_budget.hpp"

namespace eomgen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

using Freq = std::vector<numeric>;

struct FreqLess {
    bool operator()(const Freq& a, const Freq& b) const {
        const size_t n = std::max(a.size(), b.size());
        for (size_t i = 0; i < n; ++i) {
            const numeric x = i < a.size() ? a[i] : numeric(0);
            const numeric y = i < b.size() ? b[i] : numeric(0);
            const int c = x.compare(y);
            if (c != 0) return c < 0;
        }
        return false;
    }
};

using Poly = std::map<Freq, ex, FreqLess>;

bool freq_is_zero(const Freq& f) {
    for (const auto& x : f)
        if (!x.is_zero()) return false;
    return true;
}

Freq trimmed(Freq f) {
    while (!f.empty() && f.back().is_zero()) f.pop_back();
    return f;
}

// The linear decomposition of a trig argument: Σ k_j atom_j + p·π (atom "1" holds
// rational radians).
struct Linear {
    std::vector<std::pair<ex, numeric>> parts;  // atom, rational coefficient
    numeric pi_multiple = 0;
    bool ok = true;
};

Linear decompose(const ex& arg) {
    Linear lin;
    const ex e = bounded_expand(arg, "simplification");
    auto add_term = [&](const ex& t) {
        if (GiNaC::is_a<numeric>(t)) {
            const numeric& n = GiNaC::ex_to<numeric>(t);
            if (!n.is_rational()) {
                lin.ok = false;
                return;
            }
            lin.parts.emplace_back(ex(1), n);
            return;
        }
        if (t.is_equal(GiNaC::Pi)) {
            lin.pi_multiple += 1;
            return;
        }
        if (GiNaC::is_a<GiNaC::symbol>(t)) {
            lin.parts.emplace_back(t, numeric(1));
            return;
        }
        if (GiNaC::is_a<GiNaC::mul>(t) && t.nops() == 2) {
            ex a = t.op(0), b = t.op(1);
            if (GiNaC::is_a<numeric>(a)) std::swap(a, b);
            if (GiNaC::is_a<numeric>(b) && GiNaC::ex_to<numeric>(b).is_rational()) {
                const numeric& c = GiNaC::ex_to<numeric>(b);
                if (a.is_equal(GiNaC::Pi)) {
                    lin.pi_multiple += c;
                    return;
                }
                if (GiNaC::is_a<GiNaC::symbol>(a)) {
                    lin.parts.emplace_back(a, c);
                    return;
                }
            }
        }
        lin.ok = false;
    };
    if (GiNaC::is_a<GiNaC::add>(e))
        for (size_t i = 0; i < e.nops(); ++i) add_term(e.op(i));
    else
        add_term(e);
    return lin;
}

bool is_sin(const ex& e) { return GiNaC::is_the_function<GiNaC::sin_SERIAL>(e); }
bool is_cos(const ex& e) { return GiNaC::is_the_function<GiNaC::cos_SERIAL>(e); }
bool is_trig(const ex& e) { return is_sin(e) || is_cos(e) || GiNaC::is_the_function<GiNaC::tan_SERIAL>(e); }
const GiNaC::basic* node(const ex& e) { return &GiNaC::ex_to<GiNaC::basic>(e); }
size_t terms_of(const ex& e) { return GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1; }

class Converter {
public:
    explicit Converter(size_t max_terms) : max_terms_(max_terms) {}

    Poly convert(const ex& e) {
        auto it = memo_.find(node(e));
        if (it != memo_.end()) return it->second.second;
        Poly p = compute(e);
        memo_.emplace(node(e), std::make_pair(e, p));
        return p;
    }

    const std::vector<ex>& atoms() const { return atoms_; }

private:
    size_t max_terms_;
    mutable double work_ = 0;  // terms multiplied out so far (product)
    std::vector<ex> atoms_;
    std::map<ex, size_t, GiNaC::ex_is_less> atom_index_;
    // Keyed by node address; the stored ex keeps the node alive.
    std::unordered_map<const GiNaC::basic*, std::pair<ex, Poly>> memo_;

    size_t atom(const ex& a) {
        auto it = atom_index_.find(a);
        if (it != atom_index_.end()) return it->second;
        atoms_.push_back(a);
        atom_index_[a] = atoms_.size() - 1;
        return atoms_.size() - 1;
    }

    static Poly constant(const ex& e) { return Poly{{Freq{}, e}}; }

    static void accumulate(Poly& into, const Freq& f, const ex& c) {
        auto it = into.find(f);
        if (it == into.end())
            into.emplace(f, c);
        else
            it->second = it->second + c;
    }

    Poly product(const Poly& a, const Poly& b) const {
        if (max_terms_ && a.size() * b.size() > 4 * max_terms_) throw TrigFormTooLarge();
        Poly r;
        for (const auto& [fa, ca] : a)
            for (const auto& [fb, cb] : b) {
                Freq f(std::max(fa.size(), fb.size()), numeric(0));
                for (size_t i = 0; i < fa.size(); ++i) f[i] += fa[i];
                for (size_t i = 0; i < fb.size(); ++i) f[i] += fb[i];
                // Both are expanded: their product has at most nops · nops terms before
                // like terms merge. Far beyond the budget, it is not formed at all.
                if (max_terms_ && terms_of(ca) * terms_of(cb) > 400 * max_terms_) throw TrigFormTooLarge();
                // And all the products of one conversion together.
                work_ += static_cast<double>(terms_of(ca) * terms_of(cb));
                if (max_terms_ && work_ > 2500.0 * static_cast<double>(max_terms_)) throw TrigFormTooLarge();
                if (work_ > max_canonical_work)
                    throw ExpressionTooLarge("simplification: the closed form of one expression needs more than " +
                                             terms_text(max_canonical_work) +
                                             " products of terms (--simplify auto keeps such results shared)");
                const ex c = bounded_expand(ca * cb, "simplification");
                if (max_terms_ && GiNaC::is_a<GiNaC::add>(c) && c.nops() > 20 * max_terms_) throw TrigFormTooLarge();
                accumulate(r, trimmed(f), c);
            }
        if (max_terms_ && r.size() > max_terms_) throw TrigFormTooLarge();
        return r;
    }

    bool has_trig(const ex& e) {
        if (is_trig(e)) return true;
        for (size_t i = 0; i < e.nops(); ++i)
            if (has_trig(e.op(i))) return true;
        return false;
    }

    Poly compute(const ex& e) {
        if (GiNaC::is_a<GiNaC::add>(e)) {
            Poly r;
            for (size_t i = 0; i < e.nops(); ++i)
                for (const auto& [f, c] : convert(e.op(i))) accumulate(r, f, c);
            return r;
        }
        if (GiNaC::is_a<GiNaC::mul>(e)) {
            Poly r = constant(1);
            for (size_t i = 0; i < e.nops(); ++i) r = product(r, convert(e.op(i)));
            return r;
        }
        if (GiNaC::is_a<GiNaC::power>(e)) {
            const ex expo = e.op(1);
            if (GiNaC::is_a<numeric>(expo) && GiNaC::ex_to<numeric>(expo).is_pos_integer()) {
                long n = GiNaC::ex_to<numeric>(expo).to_long();
                Poly base = convert(e.op(0)), r = constant(1);
                while (n > 0) {
                    if (n & 1) r = product(r, base);
                    n >>= 1;
                    if (n) base = product(base, base);
                }
                return r;
            }
            return constant(e);
        }
        if (is_sin(e) || is_cos(e)) {
            const Linear lin = decompose(e.op(0));
            if (!lin.ok) return constant(e);
            Freq f;
            for (const auto& [a, k] : lin.parts) {
                const size_t i = atom(a);
                if (f.size() <= i) f.resize(i + 1, numeric(0));
                f[i] += k;
            }
            f = trimmed(f);
            Freq neg = f;
            for (auto& x : neg) x = -x;
            // exp(±i p π), exactly where GiNaC knows the values.
            const ex phase = lin.pi_multiple * GiNaC::Pi;
            const ex c = GiNaC::cos(phase), s = GiNaC::sin(phase);
            const ex plus = c + GiNaC::I * s, minus = c - GiNaC::I * s;
            Poly r;
            if (is_cos(e)) {
                accumulate(r, f, plus / 2);
                accumulate(r, neg, minus / 2);
            } else {
                accumulate(r, f, plus / (2 * GiNaC::I));
                accumulate(r, neg, -minus / (2 * GiNaC::I));
            }
            return r;
        }
        return constant(e);
    }
};

bool has_float(const ex& e) {
    if (GiNaC::is_a<numeric>(e)) return !GiNaC::ex_to<numeric>(e).is_rational() && !GiNaC::ex_to<numeric>(e).is_zero();
    for (size_t i = 0; i < e.nops(); ++i)
        if (has_float(e.op(i))) return true;
    return false;
}

// The numeric factor of a product term.
numeric term_number(const ex& t) {
    if (GiNaC::is_a<numeric>(t)) return GiNaC::ex_to<numeric>(t);
    if (GiNaC::is_a<GiNaC::mul>(t))
        for (size_t i = 0; i < t.nops(); ++i)
            if (GiNaC::is_a<numeric>(t.op(i))) return GiNaC::ex_to<numeric>(t.op(i));
    return 1;
}

// Floating-point numbers whose imaginary part is round-off (left by the
// exponentials of sin and cos) become real.
struct RealPart : GiNaC::map_function {
    ex operator()(const ex& e) override {
        if (GiNaC::is_a<numeric>(e)) {
            const numeric& n = GiNaC::ex_to<numeric>(e);
            if (!n.is_real() && !n.real().is_rational() &&
                abs(n.imag()).to_double() <= 1e-12 * std::max(1.0, abs(n.real()).to_double()))
                return n.real();
            return e;
        }
        return e.map(*this);
    }
};

// Drops round-off (|number| < 1e-12) from an expanded polynomial with floats.
ex drop_round_off(const ex& e0) {
    if (!has_float(e0)) return e0;
    RealPart real_part;
    const ex e = real_part(e0);
    const ex x = bounded_expand(e, "simplification");
    auto tiny = [](const ex& t) {
        const numeric n = term_number(t);
        return !n.is_rational() && abs(n).to_double() < 1e-12;
    };
    if (!GiNaC::is_a<GiNaC::add>(x)) return tiny(x) ? ex(0) : x;
    GiNaC::exvector kept;
    for (size_t i = 0; i < x.nops(); ++i)
        if (!tiny(x.op(i))) kept.push_back(x.op(i));
    return GiNaC::add(kept);
}

ex normal_form(const ex& c) {
    const ex cleaned = drop_round_off(bounded_expand(c, "simplification"));
    if (cleaned.is_zero()) return 0;
    ex e = GiNaC::normal(cleaned);
    // normal() returns numerator/denominator; expand the numerator for a stable shape.
    const ex nd = GiNaC::numer_denom(e);
    return drop_round_off(bounded_expand(nd.op(0), "simplification")) / bounded_expand(nd.op(1), "simplification");
}

// Canonical representative of ±k: its first non-zero component is positive.
bool is_canonical_sign(const Freq& f) {
    for (const auto& x : f)
        if (!x.is_zero()) return x.is_positive();
    return true;
}

int order_weight(const Freq& f) {
    numeric w = 0;
    for (const auto& x : f) w += abs(x);
    return static_cast<int>(w.to_double() * 1000);
}

}  // namespace

// Angles in an order of their own, independent of the order in which the
// conversion met them (GiNaC's hash order): symbols by name with numbers in names
// compared as numbers (q2 before q10), then anything else by CanonicalOrder. The
// sign convention of sums of angles (the first angle's coefficient positive:
// sin(q1 - q2), never sin(-q1 + q2) in one run and sin(q2 - q1) in the next)
// follows it.
bool natural_less(const std::string& a, const std::string& b) {
    size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
            size_t ei = i, ej = j;
            while (ei < a.size() && std::isdigit(static_cast<unsigned char>(a[ei]))) ++ei;
            while (ej < b.size() && std::isdigit(static_cast<unsigned char>(b[ej]))) ++ej;
            const std::string x = a.substr(i, ei - i), y = b.substr(j, ej - j);
            const std::string xs = x.substr(std::min(x.find_first_not_of('0'), x.size()));
            const std::string ys = y.substr(std::min(y.find_first_not_of('0'), y.size()));
            if (xs.size() != ys.size()) return xs.size() < ys.size();
            if (xs != ys) return xs < ys;
            i = ei;
            j = ej;
            continue;
        }
        if (a[i] != b[j]) return a[i] < b[j];
        ++i;
        ++j;
    }
    return a.size() - i < b.size() - j;
}

std::vector<size_t> structural_atom_order(const std::vector<ex>& atoms) {
    std::vector<size_t> order(atoms.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    CanonicalOrder keys;
    std::sort(order.begin(), order.end(), [&](size_t x, size_t y) {
        const bool sx = GiNaC::is_a<GiNaC::symbol>(atoms[x]), sy = GiNaC::is_a<GiNaC::symbol>(atoms[y]);
        if (sx != sy) return sx;
        if (sx) {
            const std::string& a = GiNaC::ex_to<GiNaC::symbol>(atoms[x]).get_name();
            const std::string& b = GiNaC::ex_to<GiNaC::symbol>(atoms[y]).get_name();
            if (a != b) return natural_less(a, b);
        }
        return keys.key(atoms[x]) < keys.key(atoms[y]);
    });
    return order;
}

std::vector<TrigTerm> trig_terms(const ex& e, size_t max_terms) {
    Converter conv(max_terms);
    const Poly converted = conv.convert(e);
    // Renumber the angles in structural order.
    const std::vector<size_t> order = structural_atom_order(conv.atoms());
    std::vector<ex> atoms;
    for (size_t k : order) atoms.push_back(conv.atoms()[k]);
    Poly p;
    for (const auto& [f, c] : converted) {
        Freq g(order.size(), numeric(0));
        for (size_t j = 0; j < order.size(); ++j)
            if (order[j] < f.size()) g[j] = f[order[j]];
        p.emplace(trimmed(g), c);
    }
    std::vector<std::pair<Freq, std::vector<TrigTerm>>> grouped;
    for (const auto& [f, c] : p) {
        if (!is_canonical_sign(f)) continue;
        if (freq_is_zero(f)) {
            const ex k = normal_form(c);
            if (!k.is_zero()) grouped.push_back({f, {TrigTerm{k, 1}}});
            continue;
        }
        Freq neg = f;
        for (auto& x : neg) x = -x;
        const auto itn = p.find(neg);
        const ex b = itn == p.end() ? ex(0) : itn->second;
        ex arg = 0;
        for (size_t i = 0; i < f.size(); ++i) arg += f[i] * atoms[i];
        const ex cos_coeff = normal_form(c + b);
        const ex sin_coeff = normal_form(GiNaC::I * (c - b));
        std::vector<TrigTerm> ts;
        if (!cos_coeff.is_zero()) ts.push_back(TrigTerm{cos_coeff, GiNaC::cos(arg)});
        if (!sin_coeff.is_zero()) ts.push_back(TrigTerm{sin_coeff, GiNaC::sin(arg)});
        if (!ts.empty()) grouped.push_back({f, ts});
    }
    std::stable_sort(grouped.begin(), grouped.end(), [](const auto& a, const auto& b) {
        const int wa = order_weight(a.first), wb = order_weight(b.first);
        if (wa != wb) return wa < wb;
        return FreqLess{}(b.first, a.first);  // theta1 before theta2
    });
    std::vector<TrigTerm> out;
    for (auto& g : grouped)
        for (auto& t : g.second) out.push_back(t);
    return out;
}

ex trig_canonical(const ex& e, size_t max_terms) {
    ex r = 0;
    for (const auto& t : trig_terms(e, max_terms)) r += t.coefficient * t.basis;
    return r;
}

bool trig_is_zero(const ex& e) { return trig_terms(e).empty(); }

namespace {

// The largest |numeric coefficient| of a polynomial, expanded in its symbols.
double largest_number_of(const ex& polynomial) {
    const ex p = bounded_expand(polynomial, "simplification");
    double largest = 0;
    const bool sum = GiNaC::is_a<GiNaC::add>(p);
    for (size_t i = 0; i < (sum ? p.nops() : 1); ++i)
        largest = std::max(largest, abs(term_number(sum ? p.op(i) : p)).to_double());
    return largest;
}

// The largest |numeric coefficient| of the canonical terms, each coefficient's
// numerator expanded in the symbols, over the largest numeric coefficient of its
// denominator: numer_denom moves a rational number's denominator there (a decimal
// typed as 5.481523181952036 is 5481523181952036 / 10^15), which the numerator's
// numbers alone would take for a coefficient of 5.5e15.
double largest_coefficient(const std::vector<TrigTerm>& terms) {
    double largest = 0;
    for (const auto& t : terms) {
        const ex nd = GiNaC::numer_denom(t.coefficient);
        const double den = largest_number_of(nd.op(1));
        largest = std::max(largest, largest_number_of(nd.op(0)) / (den > 0 ? den : 1.0));
    }
    return largest;
}

}  // namespace

bool trig_equal(const ex& a, const ex& b, double relative, size_t max_terms) {
    const std::vector<TrigTerm> diff = trig_terms(a - b, max_terms);
    if (diff.empty()) return true;
    if (!has_float(a) && !has_float(b)) return false;
    const double scale = std::max(largest_coefficient(trig_terms(a, max_terms)), largest_coefficient(trig_terms(b, max_terms)));
    return largest_coefficient(diff) <= relative * scale;
}

std::vector<MonomialTerms> split_by_monomials(const ex& e, const std::vector<GiNaC::symbol>& symbols) {
    std::vector<MonomialTerms> out;
    std::map<ex, size_t, GiNaC::ex_is_less> index;
    auto is_split_symbol = [&](const ex& s) {
        for (const auto& x : symbols)
            if (s.is_equal(x)) return true;
        return false;
    };
    for (const auto& t : trig_terms(e)) {
        const ex nd = GiNaC::numer_denom(t.coefficient);
        const ex num = bounded_expand(nd.op(0), "simplification"), den = nd.op(1);
        std::map<ex, ex, GiNaC::ex_is_less> by_monomial;
        std::vector<ex> order;
        auto add_part = [&](const ex& term) {
            ex mono = 1, rest = 1;
            const ex factors = GiNaC::is_a<GiNaC::mul>(term) ? term : GiNaC::ex(GiNaC::lst{term});
            for (size_t i = 0; i < factors.nops(); ++i) {
                const ex f = factors.op(i);
                const ex base = GiNaC::is_a<GiNaC::power>(f) ? f.op(0) : f;
                if (is_split_symbol(base))
                    mono *= f;
                else
                    rest *= f;
            }
            if (!by_monomial.count(mono)) order.push_back(mono);
            by_monomial[mono] += rest;
        };
        if (GiNaC::is_a<GiNaC::add>(num))
            for (size_t i = 0; i < num.nops(); ++i) add_part(num.op(i));
        else
            add_part(num);
        for (const auto& mono : order) {
            auto it = index.find(mono);
            if (it == index.end()) {
                index[mono] = out.size();
                out.push_back(MonomialTerms{mono, {}});
                it = index.find(mono);
            }
            out[it->second].terms.push_back(TrigTerm{normal_form(by_monomial[mono] / den), t.basis});
        }
    }
    return out;
}

}  // namespace eomgen
