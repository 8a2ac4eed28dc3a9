#include "simplification/trig_products.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "simplification/inexact_numbers.hpp"
#include "simplification/expansion_budget.hpp"

namespace eomgen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// Exponents of a product of sines and cosines of the atoms: [2j] of sin φj, [2j+1]
// of cos φj.
using Mono = std::vector<int>;
using IntPoly = std::map<Mono, long>;
using Poly = std::map<Mono, ex, std::less<Mono>>;

// Sines and cosines of integer combinations of the atoms, expanded by the
// angle-sum formulas.
class Expander {
public:
    explicit Expander(size_t atoms) : atoms_(atoms) {}

    const IntPoly& expand(bool is_cos, const std::vector<int>& c) {
        const auto key = std::make_pair(is_cos, c);
        auto it = memo_.find(key);
        if (it != memo_.end()) return it->second;
        IntPoly out;
        size_t j = 0;
        while (j < c.size() && c[j] == 0) ++j;
        if (j == c.size()) {
            if (is_cos) out[Mono(2 * atoms_, 0)] = 1;
        } else {
            const int s = c[j] > 0 ? 1 : -1;
            std::vector<int> rest = c;
            rest[j] -= s;
            const IntPoly& cos_rest = expand(true, rest);  // std::map: references stay valid
            const IntPoly& sin_rest = expand(false, rest);
            // cos(±φ + r) = C cos r ∓ S sin r;  sin(±φ + r) = ±S cos r + C sin r.
            if (is_cos) {
                add_times(out, cos_rest, 2 * j + 1, 1);
                add_times(out, sin_rest, 2 * j, -s);
            } else {
                add_times(out, cos_rest, 2 * j, s);
                add_times(out, sin_rest, 2 * j + 1, 1);
            }
        }
        return memo_[key] = std::move(out);
    }

private:
    static void add_times(IntPoly& out, const IntPoly& p, size_t slot, long sign) {
        for (const auto& [m, k] : p) {
            Mono n = m;
            ++n[slot];
            if ((out[n] += sign * k) == 0) out.erase(n);
        }
    }

    size_t atoms_;
    std::map<std::pair<bool, std::vector<int>>, IntPoly> memo_;
};

size_t term_count(const ex& coefficient) {
    const ex num = GiNaC::numer_denom(coefficient).op(0);
    return GiNaC::is_a<GiNaC::add>(num) ? num.nops() : 1;
}

bool tiny_round_off(const ex& term) {
    numeric c = 1;
    if (GiNaC::is_a<numeric>(term)) c = GiNaC::ex_to<numeric>(term);
    else if (GiNaC::is_a<GiNaC::mul>(term))
        for (size_t i = 0; i < term.nops(); ++i)
            if (GiNaC::is_a<numeric>(term.op(i))) c *= GiNaC::ex_to<numeric>(term.op(i));
    return is_inexact(c) && std::abs(c.to_double()) < 1e-12;
}

// A sum of canonical coefficients in the same normal form: rational functions with
// expanded numerators, round-off of inexact numbers dropped.
ex normal_sum(const ex& sum) {
    ex e = bounded_expand(sum, "simplification");
    const ex nd = GiNaC::numer_denom(e);
    if (!GiNaC::is_a<numeric>(nd.op(1))) e = GiNaC::normal(e);
    const ex parts = GiNaC::numer_denom(e);
    const ex num = bounded_expand(parts.op(0), "simplification");
    GiNaC::exvector kept;
    if (GiNaC::is_a<GiNaC::add>(num)) {
        for (size_t i = 0; i < num.nops(); ++i)
            if (!tiny_round_off(num.op(i))) kept.push_back(num.op(i));
    } else if (!tiny_round_off(num)) {
        kept.push_back(num);
    }
    if (kept.empty()) return 0;
    return GiNaC::add(kept) / parts.op(1);
}

// S² + C² = 1 for atom j: C^p → C^(p−2)(1 − S²) (eliminate_cos) or the mirror.
Poly reduce(const Poly& p, size_t j, bool eliminate_cos) {
    const size_t drop = eliminate_cos ? 2 * j + 1 : 2 * j, keep = eliminate_cos ? 2 * j : 2 * j + 1;
    Poly out;
    std::vector<std::pair<Mono, ex>> work(p.begin(), p.end());
    while (!work.empty()) {
        auto [m, c] = work.back();
        work.pop_back();
        if (m[drop] < 2) {
            auto it = out.find(m);
            if (it == out.end()) out.emplace(m, c);
            else it->second += c;
            continue;
        }
        Mono a = m, b = m;
        a[drop] -= 2;
        b[drop] -= 2;
        b[keep] += 2;
        work.emplace_back(a, c);
        work.emplace_back(b, -c);
    }
    return out;
}

struct Candidate {
    Poly poly;
    size_t cost = 0;
};

Candidate normalised(Poly p) {
    Candidate c;
    for (auto it = p.begin(); it != p.end();) {
        it->second = normal_sum(it->second);
        if (it->second.is_zero()) {
            it = p.erase(it);
        } else {
            c.cost += term_count(it->second);
            ++it;
        }
    }
    c.poly = std::move(p);
    return c;
}

// Whether a frequency is an angle a textbook writes as it is: up to sign, the sum
// of the coordinates along one path of parallel axes (θ2, θ3, θ2 + θ3), each once.
bool textbook_angle(std::vector<int> k, const std::vector<int>& parent, const std::vector<int>& root) {
    int first = -1, group = -1;
    for (size_t j = 0; j < k.size(); ++j)
        if (k[j] != 0) {
            if (first < 0) first = k[j];
            if (group >= 0 && group != root[j]) return false;
            group = root[j];
        }
    if (first < 0) return true;
    for (auto& x : k) {
        x *= first > 0 ? 1 : -1;
        if (x != 0 && x != 1) return false;
    }
    // The coordinates with k = 1 form a path: every one but the topmost has its
    // parallel parent among them, and exactly one has not.
    int tops = 0;
    for (size_t j = 0; j < k.size(); ++j)
        if (k[j] == 1 && (parent[j] < 0 || k[static_cast<size_t>(parent[j])] != 1)) ++tops;
    return tops == 1;
}

}  // namespace

std::optional<std::vector<ProductTerm>> trig_products(const std::vector<TrigTerm>& terms, const AngleAtoms& atoms,
                                                     bool spatial) {
    const size_t n = atoms.coordinates.size();
    std::vector<int> root(n);
    for (size_t i = 0; i < n; ++i) {
        int r = static_cast<int>(i);
        while (atoms.parallel_parent[static_cast<size_t>(r)] >= 0) r = atoms.parallel_parent[static_cast<size_t>(r)];
        root[i] = r;
    }
    auto coordinate_of = [&](const ex& s) -> int {
        for (size_t i = 0; i < n; ++i)
            if (s.is_equal(atoms.coordinates[i])) return static_cast<int>(i);
        return -1;
    };
    size_t fourier_cost = 0;
    bool forced = false, any_trig = false;
    Expander expander(n);
    Poly expanded;
    for (const auto& t : terms) {
        fourier_cost += term_count(t.coefficient);
        if (t.basis.is_equal(1)) {
            expanded[Mono(2 * n, 0)] += t.coefficient;
            continue;
        }
        any_trig = true;
        const bool is_cos = GiNaC::is_the_function<GiNaC::cos_SERIAL>(t.basis);
        if (!is_cos && !GiNaC::is_the_function<GiNaC::sin_SERIAL>(t.basis)) return std::nullopt;
        // The frequency over the coordinates.
        const ex arg = bounded_expand(t.basis.op(0), "simplification");
        std::vector<int> k(n, 0);
        const size_t count = GiNaC::is_a<GiNaC::add>(arg) ? arg.nops() : 1;
        for (size_t i = 0; i < count; ++i) {
            const ex a = GiNaC::is_a<GiNaC::add>(arg) ? arg.op(i) : arg;
            ex sym = a;
            numeric c = 1;
            if (GiNaC::is_a<GiNaC::mul>(a) && a.nops() == 2 && GiNaC::is_a<numeric>(a.op(1))) {
                sym = a.op(0);
                c = GiNaC::ex_to<numeric>(a.op(1));
            }
            const int j = coordinate_of(sym);
            if (j < 0 || !atoms.angle[static_cast<size_t>(j)] || !c.is_integer() || abs(c) > 12) return std::nullopt;
            k[static_cast<size_t>(j)] += static_cast<int>(c.to_long());
        }
        forced = forced || (spatial && !textbook_angle(k, atoms.parallel_parent, root));
        // θj = φj − φ(parent): the coefficient of atom j is kj less its children's.
        std::vector<int> c = k;
        for (size_t j = 0; j < n; ++j)
            if (atoms.parallel_parent[j] >= 0) c[static_cast<size_t>(atoms.parallel_parent[j])] -= k[j];
        for (const auto& [m, times] : expander.expand(is_cos, c)) expanded[m] += numeric(times) * t.coefficient;
    }
    if (!any_trig || fourier_cost > 400) return std::nullopt;
    // S² + C² = 1: S² everywhere first, then each atom flipped to C² where that is
    // shorter.
    std::vector<bool> eliminate_cos(n, true);
    auto build = [&]() {
        Poly p = expanded;
        for (size_t j = 0; j < n; ++j)
            if (atoms.angle[j]) p = reduce(p, j, eliminate_cos[j]);
        return normalised(std::move(p));
    };
    Candidate best = build();
    for (size_t j = 0; j < n; ++j) {
        bool squared = false;
        for (const auto& [m, c] : best.poly) squared = squared || m[2 * j] >= 2 || m[2 * j + 1] >= 2;
        if (!squared) continue;
        eliminate_cos[j] = false;
        Candidate other = build();
        if (other.cost < best.cost) best = std::move(other);
        else eliminate_cos[j] = true;
    }
    if (!forced && !(best.cost < fourier_cost || (spatial && best.cost == fourier_cost))) return std::nullopt;

    std::vector<ex> phi(n);
    for (size_t j = 0; j < n; ++j) {
        phi[j] = atoms.coordinates[j];
        for (int a = atoms.parallel_parent[j]; a >= 0; a = atoms.parallel_parent[static_cast<size_t>(a)])
            phi[j] += atoms.coordinates[static_cast<size_t>(a)];
    }
    // Lecture order: the constant, then by degree, earlier atoms and sines first.
    auto order_key = [&](const Mono& m) {
        std::vector<int> key;
        int degree = 0;
        for (int e : m) degree += e;
        key.push_back(degree);
        for (size_t j = 0; j < n; ++j) {
            key.push_back(-(m[2 * j] + m[2 * j + 1]));
            key.push_back(-m[2 * j]);
        }
        return key;
    };
    std::vector<std::pair<Mono, ex>> sorted(best.poly.begin(), best.poly.end());
    std::stable_sort(sorted.begin(), sorted.end(),
                     [&](const auto& a, const auto& b) { return order_key(a.first) < order_key(b.first); });
    std::vector<ProductTerm> out;
    for (const auto& [m, c] : sorted) {
        ProductTerm t{c, {}};
        for (size_t j = 0; j < n; ++j) {
            if (m[2 * j]) t.factors.emplace_back(GiNaC::sin(phi[j]), m[2 * j]);
            if (m[2 * j + 1]) t.factors.emplace_back(GiNaC::cos(phi[j]), m[2 * j + 1]);
        }
        out.push_back(std::move(t));
    }
    return out;
}

}  // namespace eomgen
