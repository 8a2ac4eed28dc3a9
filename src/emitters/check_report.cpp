#include "emitters/check_report.hpp"

#include <sstream>

#include "emitters/notation.hpp"

namespace eomgen {

namespace {

// What an entry of C that differs from the Christoffel C adds about its row.
std::string factorization_note(const ExpectedEntry& e, const EntryCheck& v) {
    if (e.key != "C") return "";
    const std::string row = std::to_string(e.row + 1);
    if (v.row_gives_H)
        return " (but row " + row + " gives C q_dot = H: a valid factorization, not the Christoffel one)";
    return " (C is not unique: give the whole row " + row + " to check C q_dot = H instead)";
}

}  // namespace

std::string check_report_text(const Model& model, const std::vector<ExpectedEntry>& entries,
                              const std::vector<EntryCheck>& verdicts) {
    Notation notation(model);
    std::ostringstream out;
    size_t differ = 0;
    for (size_t k = 0; k < entries.size(); ++k) {
        const ExpectedEntry& e = entries[k];
        const EntryCheck& verdict = verdicts[k];
        if (!verdict.ok()) ++differ;
        switch (verdict.outcome) {
            case EntryCheck::Outcome::Equal: out << e.label << ": ok\n"; break;
            case EntryCheck::Outcome::Differs:
                out << e.label << ": differs by " << notation.text(verdict.difference) << factorization_note(e, verdict)
                    << "\n";
                break;
            case EntryCheck::Outcome::NumericallyEqual:
                out << e.label << ": ok (numerically, at 100 random states: too large to compare symbolically)\n";
                break;
            case EntryCheck::Outcome::NumericallyDiffers:
                out << e.label << ": differs (numerically, largest relative difference "
                    << verdict.largest_relative_difference << " at 100 random states; too large to print)"
                    << factorization_note(e, verdict) << "\n";
                break;
            case EntryCheck::Outcome::EqualUpToConstant:
                out << e.label << ": ok (equal up to the constant " << notation.text(verdict.difference)
                    << ": V is defined up to a constant, here another reference height)\n";
                break;
            case EntryCheck::Outcome::OtherFactorization:
                out << e.label << ": ok (another factorization: it differs from the Christoffel C"
                    << (verdict.difference.is_zero() ? std::string() : " by " + notation.text(verdict.difference))
                    << ", but row " << e.row + 1 << " gives the same C q_dot = H; --christoffel demands the Christoffel C)\n";
                break;
        }
    }
    out << entries.size() << " entr" << (entries.size() == 1 ? "y" : "ies") << " checked: " << entries.size() - differ
        << " ok, " << differ << " differ" << (differ ? " (difference = expected - derived)" : "") << "\n";
    return out.str();
}

}  // namespace eomgen
