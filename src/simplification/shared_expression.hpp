// Walks over shared expressions (GiNaC DAGs) whose cost is proportional to the
// graph, never to the expanded tree.
//
// The derivations keep large results shared: a subexpression used in many places
// is one node. GiNaC's own printing, substitution and differentiation walk an
// expression as a tree, visiting a shared node once per path to it, which is
// exponential in the depth of the sharing (a 6-joint spatial arm's H printed as
// text does not finish). Everything that must stay cheap on any model goes
// through these instead: each distinct node is visited once.
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <vector>

#include "simplification/cse.hpp"

namespace eomgen {

/// The number of nodes of `e` written out as a tree, or `limit` + 1 if it has more
/// (counted on the graph, so it is cheap however large the tree is).
std::size_t tree_size(const GiNaC::ex& e, std::size_t limit);

/// tree_size of each of `es`, in one walk over their common graph.
std::vector<std::size_t> tree_sizes(const std::vector<GiNaC::ex>& es, std::size_t limit);

class CanonicalOrder;

/// The number of distinct nodes (operators, functions, symbols, numbers) of `es`.
/// `order`, if given, is used (and filled) for the structural keys, so that calls
/// over overlapping graphs compute each node's key once.
std::size_t graph_size(const std::vector<GiNaC::ex>& es, CanonicalOrder* order = nullptr);

/// The operations needed to evaluate `es` with every distinct node computed once
/// (the count of count_operations, each shared node counted once). A close upper
/// bound of what common-subexpression elimination achieves, without its cost.
OperationCount graph_operation_count(const std::vector<GiNaC::ex>& es, CanonicalOrder* order = nullptr);

/// `e` with the symbols of `values` replaced, each distinct node rebuilt once, so
/// the result stays shared. GiNaC's subs on a shared expression is exponential.
GiNaC::ex substitute_shared(const GiNaC::ex& e, const GiNaC::exmap& values);
std::vector<GiNaC::ex> substitute_shared(const std::vector<GiNaC::ex>& es, const GiNaC::exmap& values);

}  // namespace eomgen
