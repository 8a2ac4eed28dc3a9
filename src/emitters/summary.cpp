#include "emitters/summary.hpp"

#include "dynamics/equations.hpp"

#include <sstream>

#include "emitters/ginac_syntax.hpp"
#include "emitters/notation.hpp"
#include "simplification/shared_expression.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

// Entries of one quantity kept as shared graphs (unsimplified results): each is
// printed when it is short; otherwise its size is given, the size of the tree it
// would write out per entry and the operations of the whole quantity counted on
// its shared graph. One walk over the quantity's graph: never the tree.
class SharedEntries {
public:
    explicit SharedEntries(const std::vector<ex>& entries) : entries_(entries) {
        const std::vector<std::size_t> sizes = tree_sizes(entries, kHuge);
        for (size_t k = 0; k < entries.size(); ++k) {
            std::string t = sizes[k] <= kPrintable ? ginac_syntax(entries[k]) : "";
            if (t.empty() || t.size() > 160) {
                std::ostringstream s;
                s << "<too large to print: ";
                if (sizes[k] > kHuge)
                    s << "more than " << static_cast<double>(kHuge);
                else
                    s << sizes[k];
                s << " nodes written out>";
                t = s.str();
                too_large_ = true;
            }
            texts_.push_back(std::move(t));
        }
    }

    const std::string& text(size_t k) const { return texts_[k]; }

    /// "" when every entry was printed, else the quantity's graph-counted size.
    std::string footnote(const std::string& quantity) const {
        if (!too_large_) return "";
        const OperationCount c = graph_operation_count(entries_);
        std::ostringstream s;
        s << "(" << quantity << ", all entries together: " << c.multiplications << " multiplications, " << c.additions
          << " additions, " << c.calls << " calls on their shared graph; see --json or --cpp)\n";
        return s.str();
    }

private:
    static constexpr std::size_t kPrintable = 80, kHuge = 1000000000000000ULL;
    std::vector<ex> entries_;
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
    out << "\nmethod: " << (d.method == Method::Lagrange ? "Lagrange-Euler" : "Newton-Euler")
        << "\ntau = M(q)*qddot + H(q, qdot) + G(q)";
    bool damped = false;
    for (const auto& e : d.D) damped = damped || !e.is_zero();
    out << (damped ? " + D(qdot)" : "") << "\n\n";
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
