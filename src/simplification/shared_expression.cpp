#include "simplification/shared_expression.hpp"

#include <algorithm>
#include <cstdlib>
#include <unordered_map>
#include <unordered_set>

#include "simplification/canonical_order.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

const GiNaC::basic* node(const ex& e) { return &GiNaC::ex_to<GiNaC::basic>(e); }

// Visits every structurally distinct node of `es` once, operands before the
// expressions using them: visit(node, key, operands). Nodes are told apart by
// CanonicalOrder's key, and products are walked as they are written
// (CanonicalOrder::product: coefficient, then factors with sums in sign-normal
// form), so that what is counted does not depend on GiNaC's hash order or on
// which equal subexpressions GiNaC happened to share. Every node met is kept
// alive until the walk ends, because GiNaC's op(i) of a sum or product may build a
// new object (coefficient times term) whose address could otherwise be reused.
// (Recursive, as the CSE is: the depth is that of the model's recursion.)
template <class Visit>
class NodeWalk {
public:
    NodeWalk(Visit& visit, CanonicalOrder* order) : visit_(visit), order_(order ? *order : own_order_) {}
    void operator()(const ex& e) {
        if (!seen_address_.emplace(node(e), e).second) return;
        if (!seen_key_.insert(order_.key(e)).second) return;
        GiNaC::exvector operands;
        if (GiNaC::is_a<GiNaC::mul>(e)) {
            CanonicalOrder::Product p = order_.product(e);
            operands.reserve(p.factors.size() + 1);
            if (!p.coefficient.is_equal(1)) operands.push_back(p.coefficient);
            for (auto& f : p.factors) operands.push_back(f);
        } else {
            operands = order_.operands(e);
        }
        std::vector<std::uint64_t> keys;
        keys.reserve(operands.size());
        for (const auto& o : operands) {
            (*this)(o);
            keys.push_back(order_.key(o));
        }
        visit_(e, order_.key(e), keys, operands);
    }
    CanonicalOrder& order() { return order_; }

private:
    Visit& visit_;
    CanonicalOrder own_order_;
    CanonicalOrder& order_;
    std::unordered_map<const GiNaC::basic*, ex> seen_address_;
    std::unordered_set<std::uint64_t> seen_key_;
};

// `roots`, if given: the key of each of es.
template <class Visit>
void for_each_node(const std::vector<ex>& es, Visit visit, std::vector<std::uint64_t>* roots = nullptr,
                   CanonicalOrder* order = nullptr) {
    NodeWalk<Visit> walk(visit, order);
    for (const auto& root : es) {
        walk(root);
        if (roots) roots->push_back(walk.order().key(root));
    }
}

}  // namespace

std::size_t tree_size(const ex& e, std::size_t limit) { return tree_sizes({e}, limit)[0]; }

std::vector<std::size_t> tree_sizes(const std::vector<ex>& es, std::size_t limit) {
    std::unordered_map<std::uint64_t, std::size_t> size;
    const std::size_t cap = limit + 1;
    std::vector<std::uint64_t> roots;
    for_each_node(es, [&](const ex&, std::uint64_t key, const std::vector<std::uint64_t>& operands, const GiNaC::exvector&) {
        std::size_t s = 1;
        for (auto o : operands) s = std::min(cap, s + size.at(o));
        size[key] = s;
    }, &roots);
    std::vector<std::size_t> out;
    out.reserve(es.size());
    for (auto r : roots) out.push_back(size.at(r));
    return out;
}

std::size_t graph_size(const std::vector<ex>& es, CanonicalOrder* order) {
    std::size_t n = 0;
    for_each_node(es, [&](const ex&, std::uint64_t, const std::vector<std::uint64_t>&, const GiNaC::exvector&) { ++n; },
                  nullptr, order);
    return n;
}

OperationCount graph_operation_count(const std::vector<ex>& es, CanonicalOrder* order) {
    // Each node's own operations, its operands taken as computed (the rules of
    // count_operations, cse.hpp, applied node by node).
    auto negative_integer_power = [](const ex& f) {
        if (!GiNaC::is_a<GiNaC::power>(f) || !GiNaC::is_a<GiNaC::numeric>(f.op(1))) return false;
        const auto& k = GiNaC::ex_to<GiNaC::numeric>(f.op(1));
        return k.is_integer() && k.is_negative();
    };
    // A lone negation (-x) is a subtraction where a sum uses it, and costs one
    // addition where anything else (or an output) does.
    std::unordered_map<std::uint64_t, bool> outside_sums;  // node -> used outside a sum
    std::vector<std::uint64_t> lone_negations, roots;
    OperationCount total;
    for_each_node(es, [&](const ex& x, std::uint64_t key, const std::vector<std::uint64_t>& keys, const GiNaC::exvector& operands) {
        for (auto o : keys) outside_sums[o] |= !GiNaC::is_a<GiNaC::add>(x);
        if (GiNaC::is_a<GiNaC::add>(x)) {
            total.additions += static_cast<long>(x.nops()) - 1;
        } else if (GiNaC::is_a<GiNaC::mul>(x)) {
            long factors = 0;
            bool negate = false;
            for (const auto& f : operands) {
                if (GiNaC::is_a<GiNaC::numeric>(f)) {
                    if (f.is_equal(-1)) negate = true;
                    else if (!f.is_equal(1)) ++factors;
                } else if (!negative_integer_power(f)) {
                    ++factors;  // a / b^n: the division (counted at b^n) replaces a multiplication
                }
            }
            if (factors > 1) total.multiplications += factors - 1;
            if (negate && factors <= 1) lone_negations.push_back(key);
        } else if (GiNaC::is_a<GiNaC::power>(x)) {
            const ex k = x.op(1);
            if (GiNaC::is_a<GiNaC::numeric>(k) && GiNaC::ex_to<GiNaC::numeric>(k).is_integer()) {
                const long n = GiNaC::ex_to<GiNaC::numeric>(k).to_long();
                if (n < 0) ++total.divisions;
                if (std::labs(n) > 1) total.multiplications += std::labs(n) - 1;
            } else {
                ++total.calls;  // sqrt or pow
                if (GiNaC::is_a<GiNaC::numeric>(k) && GiNaC::ex_to<GiNaC::numeric>(k).is_negative()) ++total.divisions;
            }
        } else if (GiNaC::is_a<GiNaC::function>(x)) {
            ++total.calls;
        }
    }, &roots, order);
    for (auto r : roots) outside_sums[r] = true;
    for (auto n : lone_negations)
        if (outside_sums[n]) ++total.additions;
    return total;
}

ex substitute_shared(const ex& e, const GiNaC::exmap& values) { return substitute_shared(std::vector<ex>{e}, values)[0]; }

namespace {

// substitute_shared, node by node: memoized by address (each entry keeps its node
// alive, so an address is never reused while the walk runs).
class Substitution {
public:
    explicit Substitution(const GiNaC::exmap& values) : values_(values) {}

    ex operator()(const ex& e) {
        const auto it = memo_.find(node(e));
        if (it != memo_.end()) return it->second.second;
        ex result = e;
        if (GiNaC::is_a<GiNaC::symbol>(e)) {
            const auto v = values_.find(e);
            if (v != values_.end()) result = v->second;
        } else if (e.nops() > 0) {
            GiNaC::exvector children;
            children.reserve(e.nops());
            bool changed = false;
            for (size_t i = 0; i < e.nops(); ++i) {
                const ex o = e.op(i);
                children.push_back((*this)(o));
                if (!GiNaC::are_ex_trivially_equal(children.back(), o)) changed = true;
            }
            if (changed) result = with_operands(e, children);
        }
        memo_.emplace(node(e), std::make_pair(e, result));
        return result;
    }

private:
    const GiNaC::exmap& values_;
    std::unordered_map<const GiNaC::basic*, std::pair<ex, ex>> memo_;
};

}  // namespace

std::vector<ex> substitute_shared(const std::vector<ex>& es, const GiNaC::exmap& values) {
    Substitution substitute(values);
    std::vector<ex> out;
    out.reserve(es.size());
    for (const auto& e : es) out.push_back(substitute(e));
    return out;
}

}  // namespace eomgen
