// Building a straight-line program (Program, cse.hpp) one definition at a time,
// with value numbering: a definition equal to an earlier one reuses its
// temporary, and a number, a symbol or a negated symbol is not given one at all.
// The symbolic recursions (composite rigid body, Newton–Euler) define every
// intermediate through it, so that their results stay small.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <set>
#include <string>

#include "simplification/cse.hpp"
#include "simplification/inexact_numbers.hpp"

namespace eomgen {

class ProgramBuilder {
public:
    explicit ProgramBuilder(std::string prefix) : prefix_(std::move(prefix)) {}

    /// The value of `definition`: itself when trivial, else an existing or a new
    /// temporary.
    GiNaC::ex define(const GiNaC::ex& definition);
    /// As define, but always a symbol or a number (never a negated symbol).
    GiNaC::ex define_atom(const GiNaC::ex& definition);

    /// The section (TempNote) of the temporaries defined from now on.
    void set_section(std::string section) { section_ = std::move(section); }
    /// Names the quantity `value` (a result of define) for the reader of the code:
    /// when it is a temporary without a name, that temporary is called `name`; when
    /// it is a negated one, `neg_name` (and `neg_` is dropped again on a name that
    /// has it). Otherwise (a number, a symbol, a named temporary) nothing changes.
    void name(const GiNaC::ex& value, const std::string& name);

    const Program& program() const { return program_; }
    /// Sample values of the temporaries defined so far (for noise removal over them).
    Magnitudes& magnitudes() { return magnitudes_; }
    Program& program() { return program_; }

private:
    GiNaC::ex make(const GiNaC::ex& definition);
    std::string prefix_;
    std::string section_;
    long counter_ = 0;
    std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> known_;
    std::set<GiNaC::ex, GiNaC::ex_is_less> temps_;  // the temporaries made here
    Magnitudes magnitudes_;  // each temporary has the value of its definition
    Program program_;
};

}  // namespace eomgen
