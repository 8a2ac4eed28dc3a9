// An order of expressions that depends on their structure only.
//
// GiNaC orders the operands of sums and products by hash values that involve
// addresses (type_info pointers), so the order changes from run to run with
// address-space randomisation. Generated code must be the same bytes for the same
// input: the emitters visit and print operands in this order instead, keyed by a
// hash of the structure (symbols by name, numbers by value, sums and products as
// multisets of their operands).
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

    std::uint64_t key(const GiNaC::ex& e);
    /// The operands of e: sorted by key for sums and products, as they are otherwise.
    std::vector<GiNaC::ex> operands(const GiNaC::ex& e);

private:
    const GiNaC::exmap* definitions_;
    // Keyed by node; the ex is kept so that the node (and its address) stays alive.
    std::unordered_map<const GiNaC::basic*, std::pair<GiNaC::ex, std::uint64_t>> memo_;
};

}  // namespace eomgen
