// `eomgen check`'s report: one line per expected entry (`M[1][1]: ok`,
// `M[1][1]: differs by m1*L1^2/6`, or how it passed: numerically, up to a constant,
// as another factorization of C), then the tally (docs/expected-file.md).
#pragma once

#include <string>
#include <vector>

#include "dynamics/expected_result.hpp"
#include "model/model.hpp"

namespace eomgen {

/// The report's text; the differences in the lecture's notation (notation.hpp).
std::string check_report_text(const Model& model, const std::vector<ExpectedEntry>& entries,
                              const std::vector<EntryCheck>& verdicts);

}  // namespace eomgen
