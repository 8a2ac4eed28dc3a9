// Same input, same bytes. GiNaC orders the terms of sums and products by hash
// values seeded with the addresses of its type descriptors, so under address-space
// layout randomisation the order of terms (and with it the printed results and
// the shape of shared subexpressions) changes from run to run. eomgen therefore
// runs itself with randomisation off: at start-up it re-executes once with the
// ADDR_NO_RANDOMIZE personality (what `setarch -R` does). Where the personality
// cannot be changed, it carries on as it is.
#pragma once

namespace eomgen {

/// Re-executes the program without address randomisation, once; returns only when
/// no re-execution happened (already fixed, or not possible).
void ensure_deterministic_layout(char** argv);

}  // namespace eomgen
