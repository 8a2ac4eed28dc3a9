#include "simplification/canonical_order.hpp"

#include <algorithm>
#include <cstring>
#include <sstream>
#include <string>

#include "simplification/inexact_numbers.hpp"

namespace eomgen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
    // Combination, then a final avalanche (splitmix64).
    h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 27;
    return h;
}

std::uint64_t text_hash(const std::string& s) {
    std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
    for (unsigned char c : s) {
        h ^= c;
        h *= 1099511628211ULL;
    }
    return h;
}

// Exact numbers by their text; floating-point ones by the double they are written
// as (their digits beyond it are rounding, which varies with the order of GiNaC's
// arithmetic).
std::uint64_t number_hash(const ex& e) {
    if (GiNaC::is_a<numeric>(e) && GiNaC::ex_to<numeric>(e).is_real() && is_inexact(GiNaC::ex_to<numeric>(e))) {
        const double d = GiNaC::ex_to<numeric>(e).to_double();
        std::uint64_t bits = 0;
        std::memcpy(&bits, &d, sizeof bits);
        return mix(9, d == 0 ? 0 : bits);
    }
    std::ostringstream s;
    s << e;
    return text_hash(s.str());
}

bool is_negative_real(const ex& e) {
    return GiNaC::is_a<numeric>(e) && GiNaC::ex_to<numeric>(e).is_real() && GiNaC::ex_to<numeric>(e).is_negative();
}

bool is_integer_power(const ex& e) {
    return GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<numeric>(e.op(1)) && GiNaC::ex_to<numeric>(e.op(1)).is_integer();
}

}  // namespace

std::uint64_t CanonicalOrder::full_key(const Entry& x) const { return mix(x.magnitude, x.sign > 0 ? 1 : 2); }

const CanonicalOrder::Entry& CanonicalOrder::entry(const ex& e) {
    const GiNaC::basic* node = &GiNaC::ex_to<GiNaC::basic>(e);
    auto it = memo_.find(node);
    if (it != memo_.end()) return it->second;
    int sign = 1;
    std::uint64_t h = 0;
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
        auto d = definitions_ ? definitions_->find(e) : GiNaC::exmap::const_iterator();
        if (definitions_ && d != definitions_->end())
            h = mix(1, key(d->second));
        else
            h = mix(2, text_hash(GiNaC::ex_to<GiNaC::symbol>(e).get_name()));
    } else if (GiNaC::is_a<numeric>(e)) {
        if (is_negative_real(e)) {
            sign = -1;
            h = mix(3, number_hash(-e));
        } else {
            h = mix(3, number_hash(e));
        }
    } else if (GiNaC::is_a<GiNaC::constant>(e)) {
        h = mix(3, number_hash(e));
    } else if (GiNaC::is_a<GiNaC::add>(e)) {
        // The first term (least key without sign) decides the sign of the sum.
        std::vector<std::pair<std::uint64_t, int>> terms;
        for (size_t i = 0; i < e.nops(); ++i) {
            const Entry& t = entry(e.op(i));
            terms.emplace_back(t.magnitude, t.sign);
        }
        std::sort(terms.begin(), terms.end());
        // The sign of the first magnitude whose terms do not cancel: two terms
        // equal as doubles with opposite signs (c R - c R', R and R' apart only in
        // digits beyond the double) must not decide it, or a sum and its negation
        // would get the same sign and one sign-normal form for two values.
        sign = 1;
        for (size_t i = 0; i < terms.size();) {
            size_t j = i;
            int net = 0;
            for (; j < terms.size() && terms[j].first == terms[i].first; ++j) net += terms[j].second;
            if (net != 0) {
                sign = net > 0 ? 1 : -1;
                break;
            }
            i = j;
        }
        h = 4;
        for (const auto& [m, s] : terms) h = mix(h, mix(m, s * sign > 0 ? 1 : 2));
    } else if (GiNaC::is_a<GiNaC::mul>(e)) {
        std::vector<std::uint64_t> factors;
        for (size_t i = 0; i < e.nops(); ++i) {
            const Entry& f = entry(e.op(i));
            sign *= f.sign;
            if (!e.op(i).is_equal(1) && !e.op(i).is_equal(-1)) factors.push_back(f.magnitude);
        }
        std::sort(factors.begin(), factors.end());
        if (factors.size() == 1) {
            h = factors.front();  // -x: the magnitude of x
        } else {
            h = 5;
            for (auto k : factors) h = mix(h, k);
        }
    } else if (is_integer_power(e)) {
        const Entry& b = entry(e.op(0));
        const long n = GiNaC::ex_to<numeric>(e.op(1)).to_long();
        sign = (n % 2 != 0) ? b.sign : 1;
        h = mix(mix(6, b.magnitude), number_hash(e.op(1)));
    } else {
        // Other powers and functions: their operands with sign, in their order.
        std::uint64_t tag = GiNaC::is_a<GiNaC::power>(e) ? 7 : 8;
        if (GiNaC::is_a<GiNaC::function>(e)) tag = mix(8, text_hash(GiNaC::ex_to<GiNaC::function>(e).get_name()));
        h = tag;
        for (size_t i = 0; i < e.nops(); ++i) h = mix(h, key(e.op(i)));
    }
    return memo_.emplace(node, Entry{e, sign, h}).first->second;
}

std::uint64_t CanonicalOrder::key(const ex& e) { return full_key(entry(e)); }

std::pair<int, std::uint64_t> CanonicalOrder::product_sign_and_magnitude(const GiNaC::exvector& factors) {
    if (factors.empty()) {
        const Entry& one = entry(ex(1));
        return {one.sign, one.magnitude};
    }
    if (factors.size() == 1) {
        const Entry& f = entry(factors.front());
        return {f.sign, f.magnitude};
    }
    // As entry() does for a product.
    int sign = 1;
    std::vector<std::uint64_t> keys;
    keys.reserve(factors.size());
    for (const ex& f : factors) {
        const Entry& x = entry(f);
        sign *= x.sign;
        if (!f.is_equal(1) && !f.is_equal(-1)) keys.push_back(x.magnitude);
    }
    std::sort(keys.begin(), keys.end());
    std::uint64_t h;
    if (keys.size() == 1) {
        h = keys.front();
    } else {
        h = 5;
        for (auto k : keys) h = mix(h, k);
    }
    return {sign, h};
}

int CanonicalOrder::sign(const ex& e) { return entry(e).sign; }

std::uint64_t CanonicalOrder::magnitude(const ex& e) { return entry(e).magnitude; }

std::vector<ex> CanonicalOrder::operands(const ex& e) {
    std::vector<ex> ops;
    for (size_t i = 0; i < e.nops(); ++i) ops.push_back(e.op(i));
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
        std::vector<std::pair<std::pair<std::uint64_t, int>, ex>> keyed;
        for (const auto& o : ops) {
            const Entry& x = entry(o);
            keyed.push_back({{x.magnitude, x.sign}, o});
        }
        std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        for (size_t i = 0; i < ops.size(); ++i) ops[i] = keyed[i].second;
    }
    return ops;
}

bool CanonicalOrder::needs_normalizing(const ex& factor) {
    if (GiNaC::is_a<GiNaC::add>(factor)) return sign(factor) < 0;
    return is_integer_power(factor) && GiNaC::is_a<GiNaC::add>(factor.op(0)) && sign(factor.op(0)) < 0;
}

ex CanonicalOrder::normalized(const ex& factor) {
    // Only sums and integer powers of sums change: a symbol, function or other
    // power has sign +1.
    if (!needs_normalizing(factor)) return factor;
    const GiNaC::basic* node = &GiNaC::ex_to<GiNaC::basic>(factor);
    auto it = negated_.find(node);
    if (it != negated_.end()) return it->second.second;
    ex n;
    if (GiNaC::is_a<GiNaC::add>(factor))
        n = -factor;  // a sum times -1 is the sum of the negated terms
    else  // (sum)^n: held, since GiNaC would give the power back the sign of its
          // own order (and can loop doing so)
        n = GiNaC::power(-factor.op(0), factor.op(1)).hold();
    negated_.emplace(node, std::make_pair(factor, n));
    return n;
}

CanonicalOrder::Product CanonicalOrder::product(const ex& e) {
    Product p{numeric(1), {}};
    const std::vector<ex> factors = GiNaC::is_a<GiNaC::mul>(e) ? operands(e) : std::vector<ex>{e};
    for (const ex& f : factors) {
        if (GiNaC::is_a<numeric>(f)) {
            p.coefficient *= GiNaC::ex_to<numeric>(f);
            continue;
        }
        if (sign(f) < 0) p.coefficient = -p.coefficient;
        p.factors.push_back(normalized(f));
    }
    return p;
}

}  // namespace eomgen
