// An order of expressions, and a written form of products, that depend on the
// expressions' structure only: symbols by name, numbers by value, sums and products
// as multisets of their operands.
//
// GiNaC orders the operands of sums and products by hash values seeded with
// addresses (type_info pointers, so address-space randomisation and preloaded
// libraries change them) and with the serial numbers of symbols (so the order in
// which earlier outputs created symbols changes them). Its order is not only a
// matter of printing: when a sum is a factor of a product, GiNaC makes the sum's
// first term (in its hash order) positive and moves the sign into the product's
// coefficient, so the same value is stored as c*(x - y)*z in one run and as
// -c*(y - x)*z in another.
//
// CanonicalOrder undoes both. Its key of an expression is the same for every such
// variant; sums are ordered by the keys of their terms without sign, and a product
// is written (product()) with each sum among its factors in sign-normal form: its
// first term, in this order, positive. Every emitter visits and prints through it,
// so the same input gives the same bytes whatever GiNaC's hash order was.
#pragma once

#include <ginac/ginac.h>

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace eomgen {

class CanonicalOrder {
public:
    /// `definitions`: temporaries keyed through their definitions (so that the key
    /// does not depend on the temporaries' names); others by name.
    explicit CanonicalOrder(const GiNaC::exmap* definitions = nullptr) : definitions_(definitions) {}

    /// The same for every sign variant of e (see above); different values have
    /// different keys (up to 64-bit collisions).
    std::uint64_t key(const GiNaC::ex& e);
    /// The key of e's sign-normal form: the same for e and -e.
    std::uint64_t magnitude(const GiNaC::ex& e);

    /// The operands of e: the terms of a sum and the factors of a product in the
    /// order of their keys without sign; the operands of others as they are.
    std::vector<GiNaC::ex> operands(const GiNaC::ex& e);

    /// sign() and magnitude() of GiNaC::mul(factors), without forming it: the same
    /// as the product's for factors that are the non-numeric operands of a product
    /// (1 for none).
    std::pair<int, std::uint64_t> product_sign_and_magnitude(const GiNaC::exvector& factors);

    /// +1 or -1: the sign s for which s*e is in sign-normal form. For a sum, the sign
    /// of its first term; for a product, of its coefficient times the signs of its
    /// sum factors; for x^n (n an integer), that of x to the n; otherwise +1.
    int sign(const GiNaC::ex& e);

    /// A product as it is written: its numeric coefficient (1 if none), with the
    /// signs of its factors moved in, and its other factors in order, each sum among
    /// them (also as the base of an integer power) in sign-normal form. Anything
    /// else is taken as a product of one factor.
    struct Product {
        GiNaC::numeric coefficient;
        std::vector<GiNaC::ex> factors;
    };
    Product product(const GiNaC::ex& mul);
    /// True for a sum, or an integer power of a sum, that product() writes negated
    /// (its sum in sign-normal form): printers write such a power through product().
    bool needs_normalizing(const GiNaC::ex& factor);

private:
    struct Entry {
        GiNaC::ex keep_alive;  // the node's address stays valid while it is a key
        int sign;              // e = sign * N(e), N(e) the sign-normal form
        std::uint64_t magnitude;  // key of N(e)
    };
    const Entry& entry(const GiNaC::ex& e);
    std::uint64_t full_key(const Entry& x) const;
    GiNaC::ex normalized(const GiNaC::ex& factor);

    const GiNaC::exmap* definitions_;
    std::unordered_map<const GiNaC::basic*, Entry> memo_;
    std::unordered_map<const GiNaC::basic*, std::pair<GiNaC::ex, GiNaC::ex>> negated_;  // node -> (node, -node)
};

}  // namespace eomgen
