// Common-operand elimination: the partial sums and partial products that several
// sums or products of a program have in common are computed once (a*b*c and a*b*d
// share a*b; x + y + z and w - x - y share x + y), beyond the sharing of whole
// subexpressions that eliminate_common_subexpressions (cse.hpp) does.
//
// Every sum and product of the program (nested ones too) becomes a node: a sum of
// terms c*X (c a number, X an operand) or a number times a product of operands.
// Greedily, the pair of operands that the most nodes have in common (c1*X1 + c2*X2
// up to sign in sums, X1*X2 in products; at least two nodes) becomes a temporary of
// its own, which those nodes use instead; this repeats until no pair is shared.
// Each step removes one operation per node beyond the first, so the program never
// gets more operations; its values are the same up to the re-association of sums
// and products. Ties are broken by CanonicalOrder keys, so that the result depends
// on the program's structure only (same input, same program).
//
// The work is capped (CommonOperandLimits): nodes with many operands take no part.
#pragma once

#include <cstddef>
#include <string>

#include "simplification/cse.hpp"

namespace eomgen {

struct CommonOperandLimits {
    /// Sums and products with more operands are left as they are (a node of k
    /// operands has k(k-1)/2 pairs).
    std::size_t max_operands = 40;
    /// At most this many (pair, node) entries in all; the nodes beyond it take no part.
    std::size_t max_pairs = 300000;
};

/// `p` with its shared partial sums and products as temporaries (named prefix0,
/// prefix1, ...; the notes of `p`'s temporaries kept, the new ones in the section of
/// the first temporary that needs them). The result is not ordered or named for code:
/// prepare_for_code (program_transforms.hpp) does that. Returns `p` itself when
/// nothing is shared.
Program share_common_operands(const Program& p, const std::string& prefix = "_o", const CommonOperandLimits& limits = {});

}  // namespace eomgen
