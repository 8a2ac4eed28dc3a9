// eomgen::api::check (include/eomgen/check.hpp), as `eomgen check` runs it.
#include "eomgen/check.hpp"

#include "api/state.hpp"
#include "dynamics/expected_result.hpp"
#include "dynamics/lagrange.hpp"
#include "emitters/check_report.hpp"
#include "simplification/inexact_numbers.hpp"

namespace eomgen::api {

CheckReport check(const LoadedModel& loaded, const std::string& expected_path, const CheckOptions& options) {
    const LoadedModel::State& m = loaded.state();
    return rethrow_as_api_error(m.path, [&] {
        GiNaC::Digits = working_digits;
        // The expected file is read (and refused) before the derivation's time is spent.
        const std::string text = read_expected_file(expected_path);
        const Dynamics d = derive_lagrange(m.model);
        const std::vector<ExpectedEntry> entries = read_expected_results(m.model, d, text, expected_path);
        eomgen::CheckOptions check_options;
        check_options.christoffel = options.christoffel;
        const std::vector<EntryCheck> verdicts = check_expected_entries(m.model, d, entries, check_options);
        CheckReport report;
        report.text = check_report_text(m.model, entries, verdicts);
        report.entries = static_cast<int>(entries.size());
        for (const EntryCheck& v : verdicts)
            if (!v.ok()) ++report.differ;
        return report;
    });
}

}  // namespace eomgen::api
