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
    temps_.insert(t);
    if (!section_.empty()) program_.notes[t].section = section_;
    return t;
}

void ProgramBuilder::name(const ex& value, const std::string& name) {
    if (name.empty()) return;
    ex t = value;
    std::string wanted = name;
    if (GiNaC::is_a<GiNaC::mul>(value) && value.nops() == 2 && value.op(1).is_equal(-1)) {
        t = value.op(0);
        const std::string neg = "neg_";
        wanted = name.compare(0, neg.size(), neg) == 0 ? name.substr(neg.size()) : neg + name;
    }
    if (!GiNaC::is_a<GiNaC::symbol>(t) || !temps_.count(t)) return;  // not one of this builder's temporaries
    TempNote& note = program_.notes[t];
    if (note.name.empty()) note.name = wanted;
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
