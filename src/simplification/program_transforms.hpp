// Passes over straight-line programs (Program, see cse.hpp) that prepare them for
// code emission: specialising inputs to values, folding constants, merging equal
// temporaries, dropping unused ones and renaming them in order.
//
// Each pass keeps the invariant of Program: temps[i] = definitions[i], where a
// definition uses only temps[< i] and free symbols.
#pragma once

#include <ginac/ginac.h>

#include <set>
#include <string>
#include <vector>

#include "simplification/cse.hpp"

namespace eomgen {

/// Substitutes `values` (symbol -> expression, typically inputs -> 0) into every
/// definition and output, in order. A temporary whose definition becomes a number
/// or a single symbol is inlined; one equal to an earlier definition is merged.
Program specialise(const Program& p, const GiNaC::exmap& values);

/// Code-ready form: subexpressions without symbols are evaluated to floating-point
/// numbers; every integer power whose base is not a symbol or temporary gets its
/// base as a temporary of its own (so x^n can be written as x*x*...*x); temporaries
/// no output needs are dropped, equal ones merged, and the rest put in a canonical
/// order, the temporaries of one section (TempNote) together, sections in the order
/// the program defines them. A temporary with a noted name keeps it (w2_x), a sine
/// or cosine of a symbol is named after it (sin_q2), unless the name is in `taken`
/// or already given; the others are renamed prefix0, prefix1, ... in order.
/// The result notes the sections (and the names kept).
Program prepare_for_code(const Program& p, const std::string& prefix, const std::set<std::string>& taken = {});

/// Each product of two factors (symbols or temporaries, or the square of one) that is
/// a term, up to a numeric coefficient, of more than one definition or output gets a
/// temporary of its own (named prefix0, prefix1, ...), so that it is multiplied once:
/// value numbering (program_builder.hpp) shares whole definitions, not the products
/// inside sums. Definitions that were exactly such a product become that temporary.
/// For a program from prepare_for_code (run it again afterwards).
Program share_repeated_products(const Program& p, const std::string& prefix);

/// prepare_for_code in its two steps, for passes that go between them
/// (share_common_operands): prepare_for_code(p) is order_for_code(lower_for_code(p)).
/// lower_for_code folds, hoists and merges (its temporaries unordered and unnamed,
/// unused ones kept); order_for_code drops the unused temporaries, orders and names
/// the rest. A pass between them must keep the lowered form: numbers as doubles,
/// calls and integer powers of a symbol or temporary only.
Program lower_for_code(const Program& p);
Program order_for_code(const Program& lowered, const std::string& prefix, const std::set<std::string>& taken = {});

/// Several programs as one: temporaries of each (renamed apart), outputs in order.
Program concatenate(const std::vector<Program>& programs, const std::string& prefix);

/// Total of the counted operations (multiplications, additions, divisions, calls),
/// the measure by which alternative programs for the same outputs are compared.
long total_operations(const OperationCount& c);

}  // namespace eomgen
