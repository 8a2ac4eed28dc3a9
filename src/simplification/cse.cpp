#include "simplification/cse.hpp"

#include <cstdint>
#include <unordered_map>

#include "simplification/canonical_order.hpp"
#include "simplification/inexact_numbers.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

bool is_leaf(const ex& e) {
    return GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e);
}

// Works on expressions as CanonicalOrder writes them: every expression is its sign
// times its sign-normal form (its magnitude), and subexpressions are shared by
// magnitude. So x*y in a - x*y and in b + x*y is one temporary, whichever sign
// GiNaC gave the sums around it (GiNaC makes a sum inside a product start with a
// positive term in its hash order, which varies from run to run); and which
// subexpressions are shared, and in what order the temporaries are made, depends on
// the structure only.
class Eliminator {
public:
    explicit Eliminator(std::string prefix) : prefix_(std::move(prefix)) {}

    void count(const ex& e) {
        if (is_leaf(e)) return;
        const std::uint64_t k = order_.magnitude(e);
        if (++uses_[k] > 1) return;
        for (const ex& c : children(e)) count(c);
    }

    // e over the temporaries.
    ex build(const ex& e) {
        if (is_leaf(e)) return e;
        const ex m = build_magnitude(e);
        return order_.sign(e) < 0 ? ex(-m) : m;
    }

    Program& program() { return program_; }

private:
    // The operands of e's sign-normal form, up to sign: the factors of a product,
    // the terms of a sum, the base of an integer power, the operands of others.
    std::vector<ex> children(const ex& e) {
        if (GiNaC::is_a<GiNaC::mul>(e)) return order_.product(e).factors;
        return order_.operands(e);
    }

    // The sign-normal form of e over the temporaries.
    ex build_magnitude(const ex& e) {
        if (is_leaf(e)) return GiNaC::is_a<GiNaC::numeric>(e) ? ex(abs(GiNaC::ex_to<GiNaC::numeric>(e))) : e;
        const std::uint64_t k = order_.magnitude(e);
        auto it = built_.find(k);
        if (it != built_.end()) return it->second;
        ex rebuilt;
        if (GiNaC::is_a<GiNaC::mul>(e)) {
            const CanonicalOrder::Product p = order_.product(e);
            GiNaC::exvector factors;
            factors.reserve(p.factors.size() + 1);
            factors.push_back(abs(p.coefficient));
            for (const ex& f : p.factors) factors.push_back(build_magnitude(f));
            rebuilt = GiNaC::mul(factors);
        } else if (GiNaC::is_a<GiNaC::add>(e)) {
            const int s = order_.sign(e);
            GiNaC::exvector terms;
            for (const ex& t : order_.operands(e)) {
                const ex b = build(t);
                terms.push_back(s < 0 ? ex(-b) : b);
            }
            rebuilt = GiNaC::add(terms);
        } else if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
                   GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer()) {
            rebuilt = GiNaC::pow(build_magnitude(e.op(0)), e.op(1));
        } else {
            GiNaC::exvector ops;
            for (size_t i = 0; i < e.nops(); ++i) ops.push_back(build(e.op(i)));
            rebuilt = with_operands(e, ops);
        }
        ex result = rebuilt;
        if (!is_leaf(rebuilt) && (uses_[k] > 1 || GiNaC::is_a<GiNaC::function>(e))) {
            GiNaC::symbol t(prefix_ + std::to_string(program_.temps.size()));
            program_.temps.push_back(t);
            program_.definitions.push_back(rebuilt);
            result = t;
        }
        built_.emplace(k, result);
        return result;
    }

    std::string prefix_;
    CanonicalOrder order_;
    std::unordered_map<std::uint64_t, int> uses_;
    std::unordered_map<std::uint64_t, ex> built_;
    Program program_;
};

}  // namespace

Program eliminate_common_subexpressions(const std::vector<ex>& raw_outputs, const std::string& prefix, Noise noise) {
    const std::vector<ex> outputs = noise == Noise::Remove ? without_rounding_noise(raw_outputs) : raw_outputs;
    Eliminator el(prefix);
    for (const auto& e : outputs) el.count(e);
    std::vector<ex> outs;
    outs.reserve(outputs.size());
    for (const auto& e : outputs) outs.push_back(el.build(e));
    Program p = std::move(el.program());
    p.outputs = std::move(outs);
    return p;
}

ex with_operands(const ex& e, const GiNaC::exvector& children) {
    if (GiNaC::is_a<GiNaC::add>(e)) return GiNaC::add(children);
    if (GiNaC::is_a<GiNaC::mul>(e)) return GiNaC::mul(children);
    if (GiNaC::is_a<GiNaC::power>(e)) return GiNaC::pow(children[0], children[1]);
    ex copy = e;
    for (size_t i = 0; i < children.size(); ++i) copy.let_op(i) = children[i];
    // let_op does not evaluate: cos(q) with q replaced by 0 would stay cos(0).
    return copy.eval();
}

OperationCount& OperationCount::operator+=(const OperationCount& o) {
    multiplications += o.multiplications;
    additions += o.additions;
    divisions += o.divisions;
    calls += o.calls;
    return *this;
}

namespace {

// `in_sum`: e is a term of a sum, where a negation is written as a subtraction.
OperationCount count_in(const ex& e, bool in_sum) {
    OperationCount c;
    if (GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e)) return c;
    if (GiNaC::is_a<GiNaC::add>(e)) {
        c.additions += static_cast<long>(e.nops()) - 1;
        for (size_t i = 0; i < e.nops(); ++i) c += count_in(e.op(i), true);
        return c;
    }
    if (GiNaC::is_a<GiNaC::mul>(e)) {
        long factors = 0;
        bool negate = false;
        for (size_t i = 0; i < e.nops(); ++i) {
            const ex f = e.op(i);
            if (GiNaC::is_a<GiNaC::numeric>(f)) {
                if (f.is_equal(-1)) negate = true;
                else if (!f.is_equal(1)) ++factors;
                continue;
            }
            if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
                GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative()) {
                // a / b^n: one division instead of a multiplication.
                ++c.divisions;
                --factors;
                c += count_in(GiNaC::pow(f.op(0), -f.op(1)), false);
                ++factors;
                continue;
            }
            ++factors;
            c += count_in(f, false);
        }
        if (factors > 1) c.multiplications += factors - 1;
        if (negate && factors <= 1 && !in_sum) ++c.additions;  // a lone negation
        return c;
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
        const ex b = e.op(0), n = e.op(1);
        c += count_in(b, false);
        if (GiNaC::is_a<GiNaC::numeric>(n) && GiNaC::ex_to<GiNaC::numeric>(n).is_integer()) {
            long k = GiNaC::ex_to<GiNaC::numeric>(n).to_long();
            if (k < 0) {
                ++c.divisions;
                k = -k;
            }
            if (k > 1) c.multiplications += k - 1;
            return c;
        }
        if (n.is_equal(GiNaC::numeric(1, 2)) || n.is_equal(GiNaC::numeric(-1, 2))) {
            ++c.calls;  // sqrt
            if (n.is_equal(GiNaC::numeric(-1, 2))) ++c.divisions;
            return c;
        }
        ++c.calls;  // pow
        c += count_in(n, false);
        return c;
    }
    if (GiNaC::is_a<GiNaC::function>(e)) {
        ++c.calls;
        for (size_t i = 0; i < e.nops(); ++i) c += count_in(e.op(i), false);
        return c;
    }
    return c;
}

}  // namespace

OperationCount count_operations(const ex& e) { return count_in(e, false); }

OperationCount count_operations(const Program& p) {
    OperationCount c;
    for (const auto& d : p.definitions) c += count_operations(d);
    for (const auto& o : p.outputs) c += count_operations(o);
    return c;
}

std::vector<ex> inline_program(const Program& p) {
    GiNaC::exmap values;
    // no_pattern: the keys are symbols; pattern matching against every key at
    // every node makes substitution quadratic and very slow on large programs.
    // Every key is a symbol: no pattern matching, and no scan of the map for
    // product keys at every sum and product (GiNaC does that unless told).
    const unsigned opt = GiNaC::subs_options::no_pattern | GiNaC::subs_options::pattern_is_not_product;
    for (size_t i = 0; i < p.temps.size(); ++i) values[p.temps[i]] = p.definitions[i].subs(values, opt);
    std::vector<ex> out;
    for (const auto& o : p.outputs) out.push_back(o.subs(values, opt));
    return out;
}

}  // namespace eomgen
