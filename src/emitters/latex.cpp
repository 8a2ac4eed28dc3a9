#include "emitters/latex.hpp"

#include <cmath>
#include <functional>
#include <optional>
#include <iomanip>
#include <sstream>

#include "dynamics/lagrange.hpp"
#include "emitters/latex_notation.hpp"
#include "model/geometry.hpp"
#include "emitters/notation.hpp"
#include "emitters/templates.hpp"
#include "simplification/canonical_order.hpp"
#include "simplification/cse.hpp"
#include "simplification/shared_expression.hpp"
#include "simplification/expansion_budget.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

// The text width (17.4 cm at 10 pt) in italic-letter units, with a safety margin:
// LatexNotation's widths are estimates.
constexpr double kLineWidth = 70;

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
    return s;
}

// Names in \texttt that may break after underscores.
std::string tt(const std::string& name) {
    return "\\texttt{" + replace_all(latex_escape_text(name), "\\_", "\\_\\allowbreak{}") + "}";
}

std::string number_text(double v) {
    std::ostringstream s;
    s << std::setprecision(6) << v;
    return s.str();
}

class Writer {
public:
    Writer(const Model& model, const Dynamics& d) : model_(model), d_(d), notation_(model), ln_(notation_) {}

    struct Eq {
        std::string lhs;
        ex rhs;
    };

    std::string name(const std::string& n) const { return latex_name(model_, n); }
    std::string q(int i) const { return name(model_.coordinate(i).name); }
    std::string qd(int i) const { return name(model_.coordinate(i).name + "_dot"); }
    std::string qdd(int i) const { return name(model_.coordinate(i).name + "_ddot"); }
    std::string math(const ex& e) const { return ln_.inline_math(e); }

    /// A block of equations lhs = rhs, long right-hand sides broken into rows.
    void equations(const std::vector<Eq>& eqs) {
        if (eqs.empty()) return;
        out << "\\begin{align*}\n";
        for (size_t k = 0; k < eqs.size(); ++k) {
            const double lhs_width = latex_width(eqs[k].lhs);
            const auto rows = ln_.rows(eqs[k].rhs, kLineWidth - lhs_width - 4);
            for (size_t r = 0; r < rows.size(); ++r) {
                out << (r == 0 ? eqs[k].lhs + " &= " : "&\\quad ") << rows[r];
                out << (r + 1 < rows.size() || k + 1 < eqs.size() ? " \\\\\n" : "\n");
            }
        }
        out << "\\end{align*}\n";
    }

    /// Whether a matrix of these entries fits on a line after `lhs`.
    bool fits(const std::string& lhs, const ExMatrix& A) const {
        double widest = 0;
        for (const auto& row : A) {
            double w = 0;
            for (const auto& e : row) w += ln_.width(e) + 2;
            widest = std::max(widest, w);
        }
        return widest + latex_width(lhs) + 4 <= kLineWidth;
    }

    /// lhs = [entries] as a matrix when it fits, else one equation per entry named
    /// entry_name(i, j).
    void matrix(const std::string& lhs, const ExMatrix& A,
                const std::function<std::string(int, int)>& entry_name, bool symmetric) {
        if (fits(lhs, A)) {
            out << "\\[\n" << lhs << " = \\begin{bmatrix}";
            for (size_t i = 0; i < A.size(); ++i) {
                for (size_t j = 0; j < A[i].size(); ++j) out << (j ? " & " : "") << math(A[i][j]);
                out << (i + 1 < A.size() ? " \\\\ " : "");
            }
            out << "\\end{bmatrix}\n\\]\n";
            return;
        }
        std::vector<Eq> eqs;
        for (size_t i = 0; i < A.size(); ++i)
            for (size_t j = symmetric ? i : 0; j < A[i].size(); ++j) {
                std::string l = entry_name(static_cast<int>(i), static_cast<int>(j));
                if (symmetric && i != j) l += " = " + entry_name(static_cast<int>(j), static_cast<int>(i));
                eqs.push_back({l, A[i][j]});
            }
        equations(eqs);
    }

    void vector(const std::string& lhs, const ExVector& v, const std::function<std::string(int)>& entry_name) {
        ExMatrix column;
        for (const auto& e : v) column.push_back({e});
        matrix(lhs, column, [&](int i, int) { return entry_name(i); }, false);
    }

    /// A column vector of symbols: [s(0); s(1); ...].
    std::string column(int n, const std::function<std::string(int)>& s) const {
        std::string c = "\\begin{bmatrix}";
        for (int i = 0; i < n; ++i) c += (i ? " \\\\ " : "") + s(i);
        return c + "\\end{bmatrix}";
    }
    std::string symbol_matrix(int rows, int cols, const std::function<std::string(int, int)>& s) const {
        std::string c = "\\begin{bmatrix}";
        for (int i = 0; i < rows; ++i) {
            for (int j = 0; j < cols; ++j) c += (j ? " & " : "") + s(i, j);
            c += i + 1 < rows ? " \\\\ " : "";
        }
        return c + "\\end{bmatrix}";
    }

    /// Size of an unsimplified expression, for results too large to print.
    /// (counted on its shared graph: cheap for any size, unlike writing it out).
    std::string size_text(const ExVector& es) {
        const OperationCount c = graph_operation_count(es, &counts_order_);
        std::ostringstream s;
        s << c.multiplications << " multiplications, " << c.additions << " additions, " << c.calls
          << " function calls (" << graph_size(es, &counts_order_) << " distinct subexpressions)";
        return s.str();
    }

    /// The abbreviations used so far, as a sentence.
    std::string legend() const {
        if (notation_.legend().empty()) return "";
        std::string s = "Abbreviations: ";
        bool first = true;
        for (const auto& [abbr, meaning] : notation_.legend()) {
            const AbbreviationMeaning am = abbreviation_meaning(meaning);
            std::string tex;
            for (const auto& coord : am.coordinates) tex += (tex.empty() ? "" : " + ") + name(coord);
            const bool sum = am.coordinates.size() > 1;
            s += std::string(first ? "" : ", ") + "$" + LatexNotation::abbreviation_latex(abbr) + " = " +
                 (am.is_sin ? "\\sin" : "\\cos") + (sum ? "(" + tex + ")" : " " + tex) + "$";
            first = false;
        }
        return s + ".\n\n";
    }

    const Model& model_;
    const Dynamics& d_;
    Notation notation_;
    LatexNotation ln_;
    CanonicalOrder counts_order_;  // structural keys shared by the size tables' counts
    std::ostringstream out;
    // Where the legend of abbreviations goes (known once the whole body is written);
    // a position, not a marker in the text, which a model's doc could hold too.
    std::optional<std::streamoff> legend_at;
};

std::string joint_type(JointType t) {
    switch (t) {
        case JointType::Revolute: return "revolute";
        case JointType::Prismatic: return "prismatic";
        default: return "fixed";
    }
}

void model_section(Writer& w) {
    const Model& m = w.model_;
    auto& out = w.out;
    out << "\\section{The model}\n";
    out << "Model \\texttt{" << latex_escape_text(m.name) << "}";
    if (!m.source.empty() && m.source != "<built-in>") out << ", read from " << tt(m.source);
    out << ". Gravity: $\\mathbf{g} = (" << w.math(m.gravity[0]) << ",\\ " << w.math(m.gravity[1]) << ",\\ "
        << w.math(m.gravity[2]) << ")$ in the base frame.\n\n";
    out << "{\\small\\setlength{\\tabcolsep}{3pt}\n"
           "\\begin{longtable}{P{2.2cm}P{1.8cm}P{3.3cm}P{1.6cm}P{3.0cm}P{4.0cm}}\n\\toprule\n"
           "Link & Parent & Joint & Mass & Centre of mass (link frame) & Inertia about the centre of mass\\\\\n"
           "\\midrule\\endhead\n";
    for (const auto& link : m.links) {
        out << tt(link.name) << " & " << (link.parent < 0 ? "base" : tt(m.links[link.parent].name)) << " & ";
        if (link.joint.type == JointType::Fixed) {
            out << "fixed";
        } else {
            out << "$" << w.name(link.joint.name) << "$, " << joint_type(link.joint.type) << " along $("
                << w.math(link.joint.axis[0]) << ",\\," << w.math(link.joint.axis[1]) << ",\\,"
                << w.math(link.joint.axis[2]) << ")$";
            if (link.placement != PlacementKind::Origin)
                out << " (" << (link.placement == PlacementKind::DH ? "DH" : "modified DH") << ")";
            if (link.joint.spring_stiffness) out << "; spring $" << w.math(*link.joint.spring_stiffness) << "$";
            if (link.joint.damping) out << "; damping $" << w.math(*link.joint.damping) << "$";
            if (const auto& c = link.joint.mimic)
                out << "; coupled: $" << w.math(c->multiplier * GiNaC::ex(c->q) + c->offset) << "$ (offset in its placement)";
        }
        out << " & $" << w.math(link.mass) << "$ & $(" << w.math(link.com[0]) << ",\\allowbreak\\ "
            << w.math(link.com[1]) << ",\\allowbreak\\ " << w.math(link.com[2]) << ")$ & ";
        if (!link.has_inertia) {
            out << "point mass";
        } else {
            static const char* axes[3] = {"x", "y", "z"};
            bool any = false;
            for (int i = 0; i < 3; ++i)
                for (int j = i; j < 3; ++j)
                    if (!link.inertia[i][j].is_zero()) {
                        out << (any ? ", " : "") << "$I_{" << axes[i] << axes[j] << "} = " << w.math(link.inertia[i][j])
                            << "$";
                        any = true;
                    }
            if (!any) out << "0";
        }
        out << "\\\\\n";
    }
    out << "\\bottomrule\n\\end{longtable}}\n\n";
    out << "{\\small\\setlength{\\tabcolsep}{3pt}\n"
           "\\begin{longtable}{P{2.4cm}P{2.6cm}P{2.2cm}P{9.2cm}}\n\\toprule\n"
           "Parameter & Name & Default & Meaning\\\\\n\\midrule\\endhead\n";
    for (const auto& p : m.parameters)
        out << "$" << w.name(p.name) << "$ & " << tt(p.name) << " & " << (p.value ? number_text(*p.value) : "---")
            << " & " << latex_escape_text(p.doc) << "\\\\\n";
    out << "\\bottomrule\n\\end{longtable}}\n\n";
    out << "\\subsection*{Generalized coordinates}\n";
    out << "$q = (";
    for (int i = 0; i < m.dof(); ++i) out << (i ? ",\\allowbreak\\ " : "") << w.q(i);
    out << ")$: ";
    for (int i = 0; i < m.dof(); ++i) {
        const auto& link = m.links[m.coordinate_links[i]];
        out << (i ? "; " : "") << "$" << w.q(i) << "$, the " << joint_type(link.joint.type) << " joint of "
            << tt(link.name);
    }
    out << ". Velocities $" << w.qd(0) << ", \\dots$, accelerations $" << w.qdd(0) << ", \\dots$.\n\n";
    if (const std::string renamed = m.renamed_text(); !renamed.empty())
        out << "The file's names made identifiers: " << latex_escape_text(renamed) << ".\n\n";
    if (const std::string coupled = m.couplings_text(); !coupled.empty())
        out << "Coupled joints (mimic), with no coordinates of their own: " << latex_escape_text(coupled)
            << ". Their motion enters the kinematics through their leaders' coordinates, and each one's joint torque, "
               "times its multiplier, is in its leader's row of the equations.\n\n";
    w.legend_at = out.tellp();
}

void links_section(Writer& w, const std::vector<LinkEnergy>& links) {
    auto& out = w.out;
    out << "\\section{Kinetic and potential energy of each link}\n";
    out << "For link $i$ with mass $m_i$, centre of mass $\\mathbf{p}_{ci}$ and inertia $\\mathbf{I}_i$ about it, "
           "$T_i = \\frac{1}{2} m_i v_{ci}^2 + \\frac{1}{2}\\boldsymbol{\\omega}_i^T \\mathbf{I}_i \\boldsymbol{\\omega}_i$ "
           "and $V_i = -m_i\\,\\mathbf{g}\\cdot\\mathbf{p}_{ci}$ (plus $\\frac{1}{2}k(q-q_0)^2$ for a spring at its joint); "
           "the velocity is the time derivative of the position by the chain rule.\n\n";
    for (size_t i = 0; i < links.size(); ++i) {
        const LinkEnergy& e = links[i];
        const std::string k = std::to_string(i + 1);
        out << "\\subsection*{Link " << k << ": " << tt(e.link) << "}\n";
        if (!e.has_mass && !e.has_inertia) out << "A massless link: it carries no kinetic or gravitational energy.\n";
        std::vector<Writer::Eq> eqs;
        for (const auto& [label, value] : link_energy_equations(e, static_cast<int>(i) + 1)) {
            const std::string kernel = label.kernel == "omega" ? "\\omega" : label.kernel;
            eqs.push_back({(label.dot ? "\\dot{" + kernel + "}" : kernel) + "_{" + label.subscript + "}" +
                               (label.power != 1 ? "^" + std::to_string(label.power) : ""),
                           value});
        }
        w.equations(eqs);
    }
}

void lagrange_section(Writer& w, const ex* lagrangian) {
    const bool steps = lagrangian != nullptr;
    const Model& m = w.model_;
    const Dynamics& d = w.d_;
    auto& out = w.out;
    const int n = m.dof();
    out << "\\section{The Lagrangian and the Lagrange equations}\n";
    if (steps) {
        out << "Summing over the links, $T = \\sum_i T_i$ and $V = \\sum_i V_i$:\n";
        w.equations({{"T", d.T}, {"V", d.V}, {"\\mathcal{L} = T - V", *lagrangian}});
        out << "For each coordinate, $\\tau_i = \\frac{d}{dt}\\frac{\\partial\\mathcal{L}}{\\partial\\dot q_i} - "
               "\\frac{\\partial\\mathcal{L}}{\\partial q_i}"
            << "$ (plus the damping force where a joint has one"
            << (d.Q.empty() ? "" : ", less the generalized force $Q_i$ of the loads") << ").\n";
        for (int i = 0; i < n; ++i) {
            const LagrangeSteps& s = d.steps[i];
            out << "\\subsection*{Coordinate $" << w.q(i) << "$}\n";
            const std::string qdi = w.qd(i), qi = w.q(i);
            w.equations({{"\\frac{\\partial\\mathcal{L}}{\\partial " + qdi + "}", s.dL_dqd},
                         {"\\frac{d}{dt}\\frac{\\partial\\mathcal{L}}{\\partial " + qdi + "}", s.ddt_dL_dqd},
                         {"\\frac{\\partial\\mathcal{L}}{\\partial " + qi + "}", s.dL_dq},
                         {"\\tau_{" + std::to_string(i + 1) + "}", s.tau}});
        }
    } else {
        out << "\\emph{The intermediate steps (the per-link energies and the literal Lagrange derivatives) are left "
               "out";
        if (!d.simplified)
            out << ": the expressions are too large to print and are kept as shared subexpressions (see "
                   "\\texttt{--json} or \\texttt{--cpp})";
        else
            out << " for a model of " << n << " coordinates; the results follow";
        out << ".}\n\n";
        if (!d.simplified) {
            out << "{\\small\\begin{longtable}{P{2cm}P{14cm}}\n\\toprule\nResult & Size\\\\\n\\midrule\\endhead\n";
            // Per quantity, all its entries counted together on their shared graph.
            ExVector M_upper;
            for (int i = 0; i < n; ++i)
                for (int j = i; j < n; ++j) M_upper.push_back(d.M[i][j]);
            out << "$M$ (" << M_upper.size() << " entries) & " << w.size_text(M_upper) << "\\\\\n";
            out << "$H$ (" << n << " entries) & " << w.size_text(d.H) << "\\\\\n";
            out << "$G$ (" << n << " entries) & " << w.size_text(d.G) << "\\\\\n";
            out << "$T$ & " << w.size_text({d.T}) << "\\\\\n$V$ & " << w.size_text({d.V}) << "\\\\\n";
            out << "\\bottomrule\n\\end{longtable}}\n";
        }
    }
}

// Lecture 2's derivation: the force and moment balance of each link, then the
// elimination of the interaction forces from the tip inward (Newton–Euler).
void newton_euler_section(Writer& w, const std::vector<LinkMotion>& motion) {
    const Model& m = w.model_;
    const Dynamics& d = w.d_;
    auto& out = w.out;
    out << "\\section{Newton--Euler: force and moment balance of each link}\n";
    out << "For link $i$ with parent $p$ and children $c$, with every vector in base-frame components and "
           "moments taken about the link frame origin $o_i$:\n"
           "\\begin{align*}\n"
           "f_{p,i} - \\sum_c f_{i,c} + m_i\\,g - m_i\\,\\dot v_{c_i} &= 0\\\\\n"
           "n_{p,i} - \\sum_c \\left(n_{i,c} + r_{i,c}\\times f_{i,c}\\right) + r_{i,c_i}\\times m_i\\left(g - \\dot "
           "v_{c_i}\\right) - I_i\\,\\dot\\omega_i - \\omega_i\\times I_i\\,\\omega_i &= 0\n"
           "\\end{align*}\n"
           "where $f_{p,i}$ and $n_{p,i}$ are the force and moment the parent exerts on link $i$, $r_{i,c} = o_c - "
           "o_i$, $r_{i,c_i} = c_i - o_i$ and $I_i$ is the inertia about the centre of mass in base axes. "
           "Solving from the tip inward eliminates the interaction forces: each $f_{p,i}$ and $n_{p,i}$ follows "
           "from the children's, and the joint torque is the projection on the joint axis $z_i$, "
           "$\\tau_i = z_i^{\\mathsf T} n_{p,i}$ (revolute) or $\\tau_i = z_i^{\\mathsf T} f_{p,i}$ (prismatic).\n\n";
    if (motion.size() != m.links.size() || d.reactions.size() != m.links.size()) {
        out << "\\emph{The per-link quantities are left out for a model of this size; the results follow.}\n\n";
        return;
    }
    auto vector3 = [](const Vec3& v) { return ExVector{v[0], v[1], v[2]}; };
    const char* axis[3] = {"x", "y", "z"};
    for (size_t i = 0; i < m.links.size(); ++i) {
        const LinkMotion& lm = motion[i];
        const std::string k = std::to_string(i + 1);
        const std::string parent = m.links[i].parent < 0 ? "0" : std::to_string(m.links[i].parent + 1);
        out << "\\subsection*{Link " << k << ": " << tt(m.links[i].name) << "}\n";
        auto named = [&](const std::string& base) {
            return [base, &axis](int c) { return "(" + base + ")_{" + axis[c] + "}"; };
        };
        w.vector("\\omega_{" + k + "}", vector3(lm.omega), named("\\omega_{" + k + "}"));
        w.vector("\\dot\\omega_{" + k + "}", vector3(lm.omega_dot), named("\\dot\\omega_{" + k + "}"));
        w.vector("\\dot v_{c_{" + k + "}}", vector3(lm.acceleration), named("\\dot v_{c_{" + k + "}}"));
        const std::string f = "f_{" + parent + "," + k + "}", nn = "n_{" + parent + "," + k + "}";
        w.vector(f, vector3(lm.force), named(f));
        w.vector(nn, vector3(lm.moment), named(nn));
        const int qi = m.coordinate_index(static_cast<int>(i));
        if (qi >= 0) {
            const bool revolute = m.links[i].joint.type == JointType::Revolute;
            bool leads = false;  // joints coupled to this one add their projections
            for (const Link& l : m.links) leads = leads || (l.joint.mimic && l.joint.mimic->leader_link == static_cast<int>(i));
            out << "Projected on the joint axis, $\\tau_{" << qi + 1 << "} = z_{" << k << "}^{\\mathsf T} "
                << (revolute ? nn : f) << "$"
                << (leads ? " plus, for each joint coupled to it, that joint's projection times its multiplier" : "")
                << ":\n";
            w.equations({{"\\tau_{" + std::to_string(qi + 1) + "}", d.tau[qi]}});
        }
    }
}

// The loads' generalized forces by virtual work: δW = Σ F·δp + N·δφ = Σ_j Q_j δq_j.
void loads_section(Writer& w, const std::vector<AppliedLoad>& loads) {
    const Model& m = w.model_;
    const Dynamics& d = w.d_;
    auto& out = w.out;
    const int n = m.dof();
    bool damped = false;
    for (const auto& e : d.D) damped = damped || !e.is_zero();
    out << "\\section{External loads: generalized forces by virtual work}\n";
    out << "The loads, in base axes: each force $F_k$ acts at the point $p_k$ of its link and each torque $N_k$ on "
           "the link as a whole.\n";
    for (size_t k = 0; k < loads.size(); ++k) {
        const AppliedLoad& l = loads[k];
        const std::string K = std::to_string(k + 1);
        out << "\\subsection*{Load " << K << ": on link " << tt(m.links[static_cast<size_t>(l.link)].name) << "}\n";
        std::vector<Writer::Eq> eqs;
        const char* axis[3] = {"x", "y", "z"};
        if (!is_zero(l.force))
            for (int c = 0; c < 3; ++c) eqs.push_back({"F_{" + K + axis[c] + "}", l.force[c]});
        if (!is_zero(l.force))
            for (int c = 0; c < 3; ++c) eqs.push_back({"p_{" + K + axis[c] + "}", l.point[c]});
        if (!is_zero(l.torque))
            for (int c = 0; c < 3; ++c) eqs.push_back({"N_{" + K + axis[c] + "}", l.torque[c]});
        w.equations(eqs);
    }
    out << "In a virtual displacement $\\delta q$ the loads do the work\n"
           "\\[ \\delta W = \\sum_k \\left( F_k \\cdot \\delta p_k + N_k \\cdot \\delta\\varphi_k \\right)"
           " = \\sum_j Q_j\\, \\delta q_j, \\qquad "
           "Q_j = \\sum_k \\left( F_k \\cdot \\frac{\\partial p_k}{\\partial q_j} + N_k \\cdot J_{\\omega k, j} \\right), \\]\n"
           "with $J_{\\omega k, j}$ the $j$-th column of the angular Jacobian of load $k$'s link; the generalized forces "
           "enter the equations as $\\tau = M\\ddot q + H + G" << (damped ? " + D" : "") << " - Q$:\n";
    if (!d.simplified) {
        out << "\\emph{(not printed: " << w.size_text(d.Q) << ")}\n\n";
        return;
    }
    auto idx = [](int i) { return std::to_string(i + 1); };
    std::vector<Writer::Eq> eqs;
    for (int j = 0; j < n; ++j) eqs.push_back({"Q_{" + idx(j) + "}", d.Q[static_cast<size_t>(j)]});
    w.equations(eqs);
}

void results_section(Writer& w) {
    const Model& m = w.model_;
    const Dynamics& d = w.d_;
    auto& out = w.out;
    const int n = m.dof();
    bool damped = false;
    for (const auto& e : d.D) damped = damped || !e.is_zero();
    out << "\\section{Equations of motion}\n";
    auto idx = [](int i) { return std::to_string(i + 1); };
    auto Mij = [&](int i, int j) { return "M_{" + idx(i) + idx(j) + "}"; };
    const std::string tau = w.column(n, [&](int i) { return "\\tau_{" + idx(i) + "}"; });
    const std::string qdd = w.column(n, [&](int i) { return w.qdd(i); });
    if (n <= 6) {
        out << "\\[\n" << tau << " = " << w.symbol_matrix(n, n, Mij) << qdd << " + "
            << w.column(n, [&](int i) { return "H_{" + idx(i) + "}"; }) << " + "
            << w.column(n, [&](int i) { return "G_{" + idx(i) + "}"; });
        if (damped) out << " + " << w.column(n, [&](int i) { return "D_{" + idx(i) + "}"; });
        if (!d.Q.empty()) out << " - " << w.column(n, [&](int i) { return "Q_{" + idx(i) + "}"; });
        out << "\n\\]\n";
    } else {
        out << "\\[ \\tau = M(q)\\,\\ddot q + H(q,\\dot q) + G(q)" << (damped ? " + D(\\dot q)" : "")
            << (d.Q.empty() ? "" : " - Q(q)") << " \\]\n";
    }
    out << "with the mass matrix $M$ (effective and coupling inertias), the centrifugal and Coriolis terms $H$ and the "
           "gravity (and spring) terms $G$"
        << (damped ? ", and the damping $D$" : "") << (d.Q.empty() ? "" : " ($Q$, the loads' generalized forces, above)")
        << ":\n";
    if (!d.simplified) {
        out << "\\emph{(not printed: see the sizes above)}\n\n";
        return;
    }
    w.matrix("M(q)", d.M, Mij, true);
    w.vector("H(q, \\dot q)", d.H, [&](int i) { return "H_{" + idx(i) + "}"; });
    w.vector("G(q)", d.G, [&](int i) { return "G_{" + idx(i) + "}"; });
    if (damped) w.vector("D(\\dot q)", d.D, [&](int i) { return "D_{" + idx(i) + "}"; });

    // Lecture 2's form.
    const auto pair_of = coriolis_pairs(n);
    const int pairs = static_cast<int>(pair_of.size());
    out << "\\subsection*{In the form of the generalized inertia, centripetal and Coriolis matrices}\n";
    out << "Collecting $H$ by the squares $\\dot q_j^2$ (centripetal terms) and the products $\\dot q_j \\dot q_k$, "
           "$j<k$ (Coriolis terms):\n";
    if (n <= kMaxStepsDof) {
        out << "\\[\n" << tau << " = " << w.symbol_matrix(n, n, Mij) << qdd << " + "
            << w.symbol_matrix(n, n, [&](int i, int j) { return "h_{" + idx(i) + idx(j) + "}"; })
            << w.column(n, [&](int j) { return w.qd(j) + "^{2}"; });
        if (pairs > 0)
            out << " + "
                << w.symbol_matrix(n, pairs, [&](int i, int p) { return "c_{" + idx(i) + idx(p) + "}"; })
                << w.column(pairs, [&](int p) { return w.qd(pair_of[p].first) + " " + w.qd(pair_of[p].second); });
        out << " + " << w.column(n, [&](int i) { return "\\gamma_{" + idx(i) + "}"; }) << "\n\\]\n";
    }
    int zeros = 0;
    std::vector<Writer::Eq> eqs;
    for (const auto& c : coefficient_equations(d, n, zeros))
        eqs.push_back({c.kind == CoefficientEquation::Centripetal ? "h_{" + idx(c.i) + idx(c.j) + "}"
                       : c.kind == CoefficientEquation::Coriolis  ? "c_{" + idx(c.i) + idx(c.j) + "}"
                                                                  : "\\gamma_{" + idx(c.i) + "}",
                       c.value});
    out << "The generalized inertia matrix is $M$ above; the centripetal coefficients $h_{ij}$ (of "
           "$\\dot q_j^2$ in $\\tau_i$), the Coriolis coefficients $c_{ip}$ (of the $p$-th product)"
           " and the gravity vector $\\gamma = G$ are\n";
    w.equations(eqs);
    if (zeros > 0) out << "and the other " << zeros << " coefficients are zero.\n";
    bool diagonal_zero = true;
    for (int i = 0; i < n; ++i) diagonal_zero = diagonal_zero && d.centripetal_coefficients[i][i].is_zero();
    if (diagonal_zero && n > 1)
        out << "Note that $h_{ii} = 0$ for every $i$: a joint's own velocity squared never enters its own equation "
               "($\\Gamma_{iii} = \\frac{1}{2}\\partial M_{ii}/\\partial q_i$, and $M_{ii}$ does not depend on $q_i$ "
               "here), so the centripetal matrix is not a full matrix of distinct terms.\n\n";
}

// The damping of the modes and the state-space form of the linearized model.
void linearize_damping(Writer& w, const Linearization& lin) {
    auto& out = w.out;
    const int n = w.model_.dof();
    auto idx = [](int i) { return std::to_string(i + 1); };
    bool damped = false;
    for (const auto& row : lin.D0)
        for (const auto& e : row) damped = damped || !e.is_zero();
    if (damped) {
        out << "\\subsection*{Damping}\n"
               "With $\\Phi$ the mode shapes normalised by $\\Phi^{\\mathsf T} M_0 \\Phi = I$ (so that $\\Phi^{\\mathsf T} K "
               "\\Phi = \\operatorname{diag}(\\omega_k^2)$), the damping is proportional when $\\Phi^{\\mathsf T} D_0 \\Phi$ "
               "is diagonal; mode $k$ then has the damping ratio $\\zeta_k = (\\Phi^{\\mathsf T} D_0 \\Phi)_{kk} / "
               "(2\\omega_k)$.\n";
        if (!lin.exact_modes.empty()) {
            out << "Here every coordinate is a mode of its own ($M_0$, $K$ and $D_0$ are diagonal):\n";
            std::vector<Writer::Eq> eqs;
            for (const auto& m : lin.exact_modes) eqs.push_back({"\\zeta_{" + idx(m.coordinate) + "}", m.zeta});
            w.equations(eqs);
        }
        if (lin.modes.empty() && !lin.omega2_numeric.empty()) {
            out << "$M_0$ is not positive definite: the modal damping is not defined.\n\n";
        } else if (!lin.modes.empty() && lin.proportional) {
            out << "At the parameters' default values: ";
            for (size_t k = 0; k < lin.modes.size(); ++k)
                out << (k ? ", " : "") << "$\\zeta_{" << k + 1 << "} = "
                    << (std::isnan(lin.modes[k].zeta) ? std::string("\\text{undefined}") : number_text(lin.modes[k].zeta))
                    << "$";
            out << ".\n\n";
        } else if (!lin.modes.empty()) {
            out << "Here $\\Phi^{\\mathsf T} D_0 \\Phi$ is not diagonal (the damping is not proportional): the modes do "
                   "not decouple, and the damping ratios are those of the eigenvalues $\\lambda = -\\zeta\\omega_n \\pm "
                   "i\\,\\omega_n\\sqrt{1-\\zeta^2}$ of $A$ below, $\\zeta = -\\operatorname{Re}\\lambda / |\\lambda|$.\n\n";
        }
    }
    out << "\\subsection*{State space}\n";
    if (lin.A.empty()) {
        out << "$M_0$ is singular: the linearized model has no state-space form $\\dot x = A x + B\\tau$.\n\n";
        return;
    }
    out << "With the state $x = (\\delta q, \\delta\\dot q)$ and the joint torques $\\tau$ as the input, $\\dot x = A x + B "
           "\\tau$ with\n\\[ A = \\begin{bmatrix} 0 & I \\\\ -M_0^{-1} K & -M_0^{-1} D_0 \\end{bmatrix},\\qquad B = "
           "\\begin{bmatrix} 0 \\\\ M_0^{-1} \\end{bmatrix}: \\]\n";
    ExMatrix A_low(lin.A.begin() + n, lin.A.end()), B_low(lin.B.begin() + n, lin.B.end());
    w.matrix("\\begin{bmatrix} -M_0^{-1} K & -M_0^{-1} D_0 \\end{bmatrix}", A_low,
             [&](int i, int j) { return "A_{" + idx(n + i) + "," + idx(j) + "}"; }, false);
    w.matrix("M_0^{-1}", B_low, [&](int i, int j) { return "B_{" + idx(n + i) + "," + idx(j) + "}"; }, false);
    if (!lin.eigenvalues.empty()) {
        out << "At the parameters' default values the eigenvalues of $A$ are ";
        for (size_t k = 0; k < lin.eigenvalues.size(); ++k) {
            const auto l = lin.eigenvalues[k];
            out << (k ? ", " : "") << "$" << number_text(l.real() == 0 ? 0.0 : l.real());
            if (l.imag() != 0) out << (l.imag() < 0 ? " - " : " + ") << number_text(std::abs(l.imag())) << "i";
            out << "$";
        }
        out << ".\n\n";
    }
}

void linearize_section(Writer& w, const Linearization& lin) {
    const Model& m = w.model_;
    auto& out = w.out;
    const int n = m.dof();
    auto idx = [](int i) { return std::to_string(i + 1); };
    out << "\\section{Small oscillations}\n";
    out << "About the equilibrium $";
    for (int i = 0; i < n; ++i) out << (i ? ",\\ " : "") << w.q(i) << " = " << w.ln_.expression_latex(lin.point[i].second);
    out << "$ (where $G(q_0) = 0$), with $\\dot q = 0$ and $q = q_0 + \\delta q$, the equations of motion become to "
           "first order (the velocity terms are quadratic and drop out)\n"
           "\\[ M_0\\,\\delta\\ddot q + D_0\\,\\delta\\dot q + K\\,\\delta q = 0,\\qquad M_0 = M(q_0),\\quad K = "
           "\\left.\\frac{\\partial G}{\\partial q}\\right|_{q_0},\\quad D_0 = \\left.\\frac{\\partial D}{\\partial \\dot "
           "q}\\right|_{\\dot q = 0}, \\]\n";
    w.matrix("M_0", lin.M0, [&](int i, int j) { return "M_{0," + idx(i) + idx(j) + "}"; }, true);
    w.matrix("K", lin.K, [&](int i, int j) { return "K_{" + idx(i) + idx(j) + "}"; }, false);
    w.matrix("D_0", lin.D0, [&](int i, int j) { return "D_{0," + idx(i) + idx(j) + "}"; }, false);
    if (lin.coulomb_left_out) out << "(Coulomb friction has no derivative at $\\dot q = 0$ and is left out of $D_0$.)\n\n";
    if (!lin.exact) out << "($M_0$ and $K$ at the parameters' default values.) ";
    out << "Trying $\\delta q = v\\cos\\omega t$ gives $(K - \\omega^2 M_0)\\,v = 0$, so the natural frequencies are the "
           "roots of $\\det(K - \\omega^2 M_0) = 0$" << (lin.exact ? ",\n" : ".\n\n");
    if (lin.exact) {
        // The polynomial itself only while it is short (degree 2 at most): expanded, a
        // 3-coordinate one runs over pages.
        const GiNaC::symbol omega("omega");
        if (lin.symbolic)
            w.equations({{"\\det(K - \\omega^2 M_0)", lin.characteristic.subs(lin.lambda == GiNaC::pow(omega, 2))}});
        out << "(of degree " << n - lin.infinite << " in $\\omega^2$";
        if (lin.infinite > 0)
            out << ": $M_0$ is singular, so " << lin.infinite << " of the " << n
                << " frequencies " << (lin.infinite == 1 ? "is" : "are")
                << " infinite, a massless coordinate following the others instantly";
        out << ").\n";
    }
    if (!lin.exact) {
    } else if (lin.symbolic && !lin.omega2.empty()) {
        out << "\\begin{align*}\n";
        for (size_t k = 0; k < lin.omega2.size(); ++k)
            out << "\\omega_{" << k + 1 << "}^2 &= " << w.ln_.expression_latex(lin.omega2[k])
                << (k + 1 < lin.omega2.size() ? " \\\\\n" : "\n");
        out << "\\end{align*}\n";
    } else if (!lin.symbolic) {
        out << "The characteristic polynomial has degree above 2; its roots are given numerically only.\n\n";
    }
    if (!lin.omega2_numeric.empty()) {
        out << "At the parameters' default values:\n\n\\begin{center}\\begin{tabular}{rrrr}\n\\toprule\n"
               "& $\\omega^2$ (1/s$^2$) & $\\omega$ (rad/s) & $f$ (Hz)\\\\\n\\midrule\n";
        for (size_t k = 0; k < lin.omega2_numeric.size(); ++k) {
            const double w2 = lin.omega2_numeric[k];
            out << k + 1 << " & ";
            if (std::isinf(w2))
                out << "$\\infty$ & $\\infty$ & $\\infty$";
            else if (w2 < 0)
                out << number_text(w2) << " & \\multicolumn{2}{l}{unstable}";
            else
                out << number_text(w2) << " & " << number_text(std::sqrt(w2)) << " & "
                    << number_text(std::sqrt(w2) / (2 * M_PI));
            out << "\\\\\n";
        }
        out << "\\bottomrule\n\\end{tabular}\\end{center}\n";
    }
    linearize_damping(w, lin);
}

// The adaptive-control form of the regressor (dynamics/adaptive_regressor.hpp).
void adaptive_regressor_section(Writer& w, bool damped) {
    auto& out = w.out;
    out << "\\subsection{Adaptive-control form}\n";
    out << "For Slotine and Li's adaptive controller, with reference velocities $\\dot q_r$ and accelerations "
           "$\\ddot q_r$ (e.g.\\ $\\dot q_r = \\dot q_d - \\Lambda (q - q_d)$), the same parameters enter "
           "linearly in\n";
    out << "\\[ Y_r(q, \\dot q, \\dot q_r, \\ddot q_r)\\,\\pi = Y_{r,b}\\,\\pi_b = M(q)\\,\\ddot q_r + "
           "C(q, \\dot q)\\,\\dot q_r + G(q)"
        << (damped ? " + D(\\dot q)" : "") << " \\]\n";
    out << "with $C$ of the Christoffel symbols of $M$,\n";
    out << "\\[ C_{ij} = \\sum_k \\Gamma_{ijk}\\,\\dot q_k, \\qquad \\Gamma_{ijk} = \\tfrac12 "
           "\\Bigl(\\frac{\\partial M_{ij}}{\\partial q_k} + \\frac{\\partial M_{ik}}{\\partial q_j} - "
           "\\frac{\\partial M_{jk}}{\\partial q_i}\\Bigr), \\]\n";
    out << "so that $\\dot M - 2C$ is skew-symmetric"
        << (damped ? "; the friction $D$ acts on the measured $\\dot q$" : "")
        << ". $Y_r$ has the columns of $Y$ and equals it at $\\dot q_r = \\dot q$, $\\ddot q_r = \\ddot q$. "
           "It comes from the same recursion run with two angular velocities, $\\omega$ from $\\dot q$ and "
           "$\\omega_r$ from $\\dot q_r$, each product $x\\,y$ of two velocity terms replaced by "
           "$\\tfrac12(x\\,y_r + x_r\\,y)$.\n\n";
}

// The standard and the base inertial parameters (docs/identification.md).
void regressor_section(Writer& w, const RegressorDocument& r) {
    auto& out = w.out;
    out << "\\section{Inertial parameters}\n";
    out << "The equations of motion are linear in the " << r.standard_parameters
        << " standard parameters $\\pi$: per link $k$ its mass $m_k$, first moments $m_k c_{k}$ and the inertia "
           "tensor $I_k$ about the link frame's origin (tensor elements, link axes), then the joints' rotor "
           "inertias, friction coefficients and spring constants: $\\tau = Y(q, \\dot q, \\ddot q)\\,\\pi$, with "
           "$Y$ from the Newton--Euler recursion in its linear form. Only "
        << r.base.size()
        << " combinations of them are identifiable from joint torques, the base parameters of "
           "$\\tau = Y_b\\,\\pi_b$:\n";
    out << "\\begin{align*}\n";
    for (size_t k = 0; k < r.base.size(); ++k) {
        std::string rhs;
        for (const ParameterTerm& t : r.base[k]) {
            const ex& c = t.coefficient;
            const std::string name = w.name(t.name);
            std::string term = c.is_equal(1)    ? name
                               : c.is_equal(-1) ? "-" + name
                               : GiNaC::is_a<GiNaC::add>(c) ? "\\left(" + w.ln_.expression_latex(c) + "\\right) " + name
                                                            : w.ln_.expression_latex(c) + "\\, " + name;
            if (rhs.empty())
                rhs = term;
            else
                rhs += term[0] == '-' ? " - " + term.substr(1) : " + " + term;
        }
        out << "\\pi_{b," << k + 1 << "} &= " << rhs << (k + 1 < r.base.size() ? " \\\\\n" : "\n");
    }
    out << "\\end{align*}\n";
    if (!r.assumptions.empty()) {
        out << "These hold where ";
        for (size_t k = 0; k < r.assumptions.size(); ++k)
            out << (k ? ", " : "") << "$" << w.ln_.expression_latex(r.assumptions[k]) << " \\neq 0$";
        out << ".\n";
    }
    out << "\n";
    if (r.adaptive) adaptive_regressor_section(w, r.damped);
}

}  // namespace

std::string emit_latex(const Model& model, const Dynamics& d, const DocumentPlan& plan, const Linearization* lin) {
    Writer w(model, d);
    print_sections(w, model, d, plan, lin);
    std::string body = w.out.str();
    if (w.legend_at) body.insert(static_cast<size_t>(*w.legend_at), w.legend());
    const std::string doc = fill_template(
        latex_document_template(),
        {{"title", latex_escape_text(model.title.empty() ? model.name : model.title)},
         {"subtitle", "Generated by eomgen " EOMGEN_VERSION " (" +
                          std::string(d.method == Method::Lagrange ? "Lagrange--Euler" : "Newton--Euler") + ")"},
         {"body", body}});
    return "% Generated by eomgen " EOMGEN_VERSION " from " + latex_escape_text(model.name) + ": do not edit.\n" + doc;
}

}  // namespace eomgen
