#include "simplification/program_builder.hpp"

#include "simplification/inexact_numbers.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

bool is_atom(const ex& e) {
    return GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e);
}

}  // namespace

ex ProgramBuilder::make(const ex& definition) {
    auto it = known_.find(definition);
    if (it != known_.end()) return it->second;
    GiNaC::symbol t(prefix_ + std::to_string(counter_++));
    program_.temps.push_back(t);
    program_.definitions.push_back(definition);
    magnitudes_.set(t, magnitudes_.value(definition));
    known_.emplace(definition, t);
    return t;
}

ex ProgramBuilder::define(const ex& raw) {
    const ex definition = without_tiny_terms(raw, &magnitudes_);
    if (is_atom(definition)) return definition;
    // -x: free wherever it is used (a subtraction instead of an addition).
    if (GiNaC::is_a<GiNaC::mul>(definition) && definition.nops() == 2 && is_atom(definition.op(0)) &&
        definition.op(1).is_equal(-1))
        return definition;
    // A sign-flipped copy of an earlier definition.
    auto it = known_.find(-definition);
    if (it != known_.end()) return -it->second;
    return make(definition);
}

ex ProgramBuilder::define_atom(const ex& raw) {
    const ex definition = without_tiny_terms(raw, &magnitudes_);
    if (is_atom(definition)) return definition;
    return make(definition);
}

}  // namespace eomgen
