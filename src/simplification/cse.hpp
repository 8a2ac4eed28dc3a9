// Common-subexpression elimination: a set of expressions (a GiNaC DAG with much
// shared and repeated structure) becomes a straight-line program of named
// temporaries, evaluated in order, and outputs over those temporaries.
//
// Every structurally repeated subexpression is computed once; every sine and
// cosine is a temporary of its own (computed once per argument). The program is
// what the JSON "subexpressions", the generated C++ and the numeric evaluator
// are made from.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

namespace eomgen {

/// What a temporary of a recursion stands for, for the reader of generated code:
/// `name` the quantity (w2_x: the x component of link 2's angular velocity), empty
/// for an intermediate; `section` the stage of the recursion that defines it
/// ("link 'forearm': velocities and accelerations"), empty outside a recursion.
struct TempNote {
    std::string name;
    std::string section;
};

struct Program {
    std::vector<GiNaC::symbol> temps;      // x0, x1, ...
    std::vector<GiNaC::ex> definitions;    // temps[i] = definitions[i]; may use temps[< i]
    std::vector<GiNaC::ex> outputs;        // over the temporaries and the free symbols
    /// Notes on some temporaries (by temporary); the passes of
    /// program_transforms.hpp carry them over to the temporaries that take their place.
    std::map<GiNaC::ex, TempNote, GiNaC::ex_is_less> notes;
    /// The note of temporary `t`, or nullptr.
    const TempNote* note(const GiNaC::ex& t) const {
        auto it = notes.find(t);
        return it == notes.end() ? nullptr : &it->second;
    }
};

/// Whether the outputs given to eliminate_common_subexpressions still need the
/// rounding noise removed (inexact_numbers.hpp), or are results that had it removed
/// already (the fields of a Dynamics) and would only be walked again for nothing.
enum class Noise { Remove, AlreadyRemoved };

/// Options: `prefix` names the temporaries (prefix0, prefix1, ...).
Program eliminate_common_subexpressions(const std::vector<GiNaC::ex>& outputs, const std::string& prefix = "x",
                                        Noise noise = Noise::Remove);

/// Operation counts of straight-line code: a sum of k terms is k-1 additions, a
/// product of k factors k-1 multiplications (a factor -1 is a negation, counted as
/// an addition, except in a term of a sum, where it is a subtraction: x - y and
/// -x + y are one addition each, whichever sign GiNaC gave the sum), x^n with integer n as repeated multiplications (plus a division
/// when n < 0), other powers and functions as calls.
struct OperationCount {
    long multiplications = 0;
    long additions = 0;
    long divisions = 0;
    long calls = 0;  // sin, cos, sqrt, pow, ...
    OperationCount& operator+=(const OperationCount& o);
};
OperationCount count_operations(const GiNaC::ex& e);
OperationCount count_operations(const Program& p);

/// `e` with its operands replaced by `children` (same count), re-evaluated.
GiNaC::ex with_operands(const GiNaC::ex& e, const GiNaC::exvector& children);

/// Substitutes the temporaries back (for small programs and for tests).
std::vector<GiNaC::ex> inline_program(const Program& p);

}  // namespace eomgen
