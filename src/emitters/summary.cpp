#include "emitters/summary.hpp"

#include "dynamics/equations.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <sstream>

#include "simplification/ginac_syntax.hpp"
#include "emitters/notation.hpp"
#include "simplification/cse.hpp"
#include "simplification/program_transforms.hpp"
#include "simplification/shared_expression.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

// Entries of one quantity kept as shared graphs (unsimplified results): each is
// printed when it is short; otherwise the operations it takes are given, per entry
// and for the whole quantity. Both are measured on the quantity's
// common-subexpression program (as the JSON writes it), not on GiNaC's graph: the
// recursions' unexpanded results are combined in GiNaC's varying order, and their
// graphs, and the trees they would write out, differ from run to run by terms left
// uncombined (c (x − y) beside −c (y − x)), which the program's sharing up to sign
// undoes.
class SharedEntries {
public:
    explicit SharedEntries(const std::vector<ex>& entries)
        : program_(eliminate_common_subexpressions(entries, "_s", Noise::AlreadyRemoved)) {
        for (size_t i = 0; i < program_.temps.size(); ++i) index_[program_.temps[i]] = i;
        const std::vector<std::size_t> sizes = tree_sizes(entries, kPrintable);  // one walk
        for (size_t k = 0; k < entries.size(); ++k) {
            std::string t = sizes[k] <= kPrintable ? ginac_syntax(entries[k]) : "";
            if (t.empty() || t.size() > 160) {
                std::ostringstream s;
                s << "<too large to print: " << total_operations(operations_of(k))
                  << " operations with its subexpressions shared>";
                t = s.str();
                too_large_ = true;
            }
            texts_.push_back(std::move(t));
        }
    }

    const std::string& text(size_t k) const { return texts_[k]; }

    /// "" when every entry was printed, else the quantity's size.
    std::string footnote(const std::string& quantity) const {
        if (!too_large_) return "";
        const OperationCount c = count_operations(program_);
        std::ostringstream s;
        s << "(" << quantity << ", all entries together: " << c.multiplications << " multiplications, " << c.additions
          << " additions, " << c.calls << " calls with common subexpressions shared; see --json or --cpp)\n";
        return s.str();
    }

private:
    static constexpr std::size_t kPrintable = 80;

    // The operations output k needs: its own and those of the temporaries it reads.
    OperationCount operations_of(size_t k) const {
        std::vector<bool> live(program_.temps.size(), false);
        std::function<void(const ex&)> mark = [&](const ex& e) {
            if (GiNaC::is_a<GiNaC::symbol>(e)) {
                const auto it = index_.find(e);
                if (it != index_.end() && !live[it->second]) {
                    live[it->second] = true;
                    mark(program_.definitions[it->second]);
                }
                return;
            }
            for (size_t i = 0; i < e.nops(); ++i) mark(e.op(i));
        };
        mark(program_.outputs[k]);
        OperationCount c = count_operations(program_.outputs[k]);
        for (size_t i = 0; i < live.size(); ++i)
            if (live[i]) c += count_operations(program_.definitions[i]);
        return c;
    }

    Program program_;
    std::map<ex, size_t, GiNaC::ex_is_less> index_;  // temporary -> its index in program_
    std::vector<std::string> texts_;  // each entry printed, or its size, once
    bool too_large_ = false;
};

}  // namespace

std::string emit_summary(const Model& model, const Dynamics& d) {
    const int n = model.dof();
    Notation notation(model);
    std::ostringstream out;
    out << model.name;
    if (!model.title.empty()) out << ": " << model.title;
    out << "\n" << n << " coordinate" << (n == 1 ? "" : "s") << ":";
    for (int i = 0; i < n; ++i) out << " " << model.coordinate(i).name;
    if (const std::string renamed = model.renamed_text(); !renamed.empty())
        out << "\nnames (the file's names made identifiers): " << renamed;
    if (const std::string coupled = model.couplings_text(); !coupled.empty())
        out << "\ncoupled joints (mimic; no coordinates of their own, their torques are in their leaders' rows): "
            << coupled;
    {
        std::string passive;
        for (int i = 0; i < n; ++i)
            if (!model.coordinate(i).actuated)
                passive += (passive.empty() ? "" : ", ") + model.coordinate(i).name + " (tau_" + std::to_string(i + 1) + " = 0)";
        if (!passive.empty())
            out << "\npassive (actuated: false, no torque; its row of the equations below equals 0): " << passive;
    }
    out << "\nmethod: " << (d.method == Method::Lagrange ? "Lagrange-Euler" : "Newton-Euler")
        << "\ntau = M(q)*qddot + H(q, qdot) + G(q)";
    bool damped = false;
    for (const auto& e : d.D) damped = damped || !e.is_zero();
    out << (damped ? " + D(qdot)" : "") << (d.Q.empty() ? "" : " - Q(q)") << "\n\n";
    // One quantity: its entries with their names, simplified or shared.
    auto quantity = [&](const std::string& name, const std::vector<std::string>& labels, const std::vector<ex>& es) {
        if (d.simplified) {
            for (size_t k = 0; k < es.size(); ++k) out << labels[k] << " = " << notation.text(es[k]) << "\n";
            return;
        }
        const SharedEntries shared(es);
        for (size_t k = 0; k < es.size(); ++k) out << labels[k] << " = " << shared.text(k) << "\n";
        out << shared.footnote(name);
    };
    std::vector<std::string> labels;
    std::vector<ex> es;
    for (int i = 0; i < n; ++i)
        for (int j = i; j < n; ++j) {
            std::string label = "M" + std::to_string(i + 1) + std::to_string(j + 1);
            if (i != j) label += " = M" + std::to_string(j + 1) + std::to_string(i + 1);
            labels.push_back(label);
            es.push_back(d.M[i][j]);
        }
    quantity("M", labels, es);
    auto vector_labels = [&](const std::string& v) {
        std::vector<std::string> ls;
        for (int i = 0; i < n; ++i) ls.push_back(v + std::to_string(i + 1));
        return ls;
    };
    out << "\n";
    quantity("H", vector_labels("H"), d.H);
    out << "\n";
    quantity("G", vector_labels("G"), d.G);
    if (damped) {
        out << "\n";
        quantity("D", vector_labels("D"), d.D);
        out << coulomb_friction_statement(model);  // which Coulomb model D uses
    }
    if (!d.Q.empty()) {
        out << "\n";
        quantity("Q", vector_labels("Q"), d.Q);  // the loads' generalized forces
    }
    if (!notation.legend().empty()) {
        out << "\nwhere";
        bool first = true;
        for (const auto& [abbr, meaning] : notation.legend()) {
            out << (first ? " " : ", ") << abbr << " = " << meaning;
            first = false;
        }
        out << "\n";
    }
    return out.str();
}

}  // namespace eomgen
